// The whole product over real processes: `sim-server` on loopback and
// `corridor_push run` against it (REST driver, MJPEG camera, vision).
// Eigen first: httplib.h pulls in <resolv.h>, whose `_res` macro breaks
// Eigen headers included after it.
#include <Eigen/Core>
#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <array>
#include <regex>
#include <sstream>

#include "process.hpp"

using namespace cp::test;

namespace {

/// The robot's velocity at the server, from `robot status --json`.
std::array<double, 3> robotVelocity(const std::string& url, const std::string& dir) {
  const auto status = run({"robot", "status", "--url", url, "--json"}, dir + "/status.log");
  EXPECT_EQ(status.code, 0) << status.output;
  const auto j = nlohmann::json::parse(status.output.substr(status.output.find('{')));
  const auto odo = j["odometry"];
  return {odo[3].get<double>(), odo[4].get<double>(), odo[5].get<double>()};
}

/// The operator's path, exactly as a lab runs it: sim-server with the
/// embedded scene and its default options, and `run` (or `sim --robot-url`)
/// with the same scene over REST and the MJPEG stream.
void embeddedSceneOverRest(const std::string& name, const std::vector<std::string>& command) {
  const std::string dir = tempDir(name);
  std::string url;
  const pid_t server = startServer(dir, url, {}, embeddedScene());
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  std::vector<std::string> args = command;
  args.insert(args.end(), {"--config", embeddedScene(), "--robot-url", url, "--headless", "--out", dir + "/run"});
  if (command[0] == "run") args.insert(args.end(), {"--camera", url + "/overhead.mjpg"});
  const auto r = run(args, dir + "/run.log");
  const auto v = robotVelocity(url, dir);
  kill(server, SIGINT);
  waitFor(server);
  const auto summary = readJson(dir + "/run/summary.json");
  const auto timestamps = readFile(dir + "/run/camera.mkv.timestamps");
  const long frames = std::count(timestamps.begin(), timestamps.end(), '\n') - 1;
  std::printf("[measured] %s on the embedded scene: exit %d, delivered %d, push %.1f s, %ld ticks, %ld frames "
              "recorded, final error %.3f m, detect p50 %.1f ms p99 %.1f ms; robot velocity after %.4f %.4f %.4f\n",
              command[0].c_str(), r.code, summary["delivered"].get<bool>(), summary["time_s"].get<double>(),
              summary["ticks"].get<long>(), frames, summary["final_error_m"].get<double>(),
              summary["timing_median"]["detect_ms"].get<double>(), summary["timing_p99"]["detect_ms"].get<double>(),
              v[0], v[1], v[2]);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(summary["delivered"].get<bool>());
  EXPECT_LT(std::abs(v[0]) + std::abs(v[1]), 0.01);
  EXPECT_LT(std::abs(v[2]), 0.02);
}

}  // namespace

// `run` on the embedded scene over REST is the lab guide's own step:
// LabGuide.TheStandInRehearsalRunsAsWritten checks it delivers and leaves the
// robot stopped (and --camera with the stream's URL is checked on the short
// scene below).

TEST(EndToEnd, SimWithRobotUrlOnTheEmbeddedSceneDelivers) {
  embeddedSceneOverRest("e2e_embedded_sim", {"sim", "--record"});
}

// `run` against sim-server on the short scene (--camera with the stream's
// URL) delivering and leaving the robot stopped is checked on the stall
// test's push below, the same run with a 1 s hang of the stream mid-push
// (a push of its own for the nominal case took 22 s of both ctest slots);
// the nominal run over REST is the lab guide's (LabGuide.*).

TEST(EndToEnd, RobotServerDyingMidPushStopsTheRunWithExit3) {
  const std::string dir = tempDir("e2e_fault");
  std::string url;
  const pid_t server = startServer(dir, url);
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const pid_t app = spawn({"run", "--config", scene("short_scene.yaml"), "--robot-url", url, "--camera",
                           url + "/overhead.mjpg", "--headless", "--out", dir + "/run"},
                          dir + "/run.log");
  std::this_thread::sleep_for(std::chrono::seconds(6));
  kill(server, SIGKILL);
  waitFor(server);
  const auto t0 = std::chrono::steady_clock::now();
  const int code = waitFor(app);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[measured] run exited %d, %.1f s after the server died\n", code, took);
  EXPECT_EQ(code, 3) << readFile(dir + "/run.log");
  const auto summary = readJson(dir + "/run/summary.json");
  EXPECT_TRUE(summary["runtime_fault"].get<bool>());
}

TEST(EndToEnd, CameraStallStopsTheRobotAndThePushResumes) {
  const std::string dir = tempDir("e2e_stall");
  std::string url;
  // The push starts about 2 s after the server; the camera stream hangs for 1 s mid-push.
  const pid_t server = startServer(dir, url, {"--stall-camera-at", "7", "--stall-camera-for", "1"});
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const auto r = run({"run", "--config", scene("short_scene.yaml"), "--robot-url", url, "--camera",
                      url + "/overhead.mjpg", "--headless", "--out", dir + "/run"},
                     dir + "/run.log");
  const auto v = robotVelocity(url, dir);
  kill(server, SIGINT);
  waitFor(server);
  EXPECT_NE(readFile(dir + "/server.log").find("camera stream stalled"), std::string::npos);
  // telemetry.csv: while the state is stale the loop marks the tick "stopped"
  // and sends zeros; afterwards the push goes on.
  std::istringstream in(readFile(dir + "/run/telemetry.csv"));
  std::string line;
  std::getline(in, line);
  int stopped = 0, moving_while_stopped = 0, pushing_after = 0, fresh_but_stopped = 0;
  double run_start = -1, longest = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = csvCells(line);
    if (c.size() < 19) continue;
    const double t = std::stod(c[0]);
    if (c[18] == "stopped") {
      ++stopped;
      if (run_start < 0) run_start = t;
      longest = std::max(longest, t - run_start);
      if (std::stod(c[15]) != 0.0 || std::stod(c[16]) != 0.0 || std::stod(c[17]) != 0.0) ++moving_while_stopped;
      // A tick with a new camera frame (its detect time is recorded) that
      // saw both tags is never stale: the robot stops only while frames are missing.
      if (c.size() > 19 && !c[19].empty() && !c[1].empty() && !c[4].empty()) ++fresh_but_stopped;
    } else {
      run_start = -1;
      if (stopped > 0 && (c[18] == "push" || c[18] == "relocate")) ++pushing_after;
    }
  }
  const auto summary = readJson(dir + "/run/summary.json");
  std::printf("[measured] stall: %d stopped ticks, longest stop %.2f s, %d non-zero among them, %d with a fresh "
              "frame, %d pushing ticks after; delivered %d, exit %d, time %.1f s, final error %.3f m; robot velocity "
              "after %.4f %.4f %.4f\n",
              stopped, longest, moving_while_stopped, fresh_but_stopped, pushing_after,
              summary["delivered"].get<bool>(), r.code, summary["time_s"].get<double>(),
              summary["final_error_m"].get<double>(), v[0], v[1], v[2]);
  // A 1 s stall minus the 0.3 s staleness timeout: the robot stands still
  // for most of it. How long it stands after the stream returns depends on
  // how busy the machine is, so that is checked in frames, not in seconds:
  // once frames with both tags come again the robot moves within a few of
  // them (the estimator re-acquires the object after the gap; measured 3).
  EXPECT_GT(longest, 0.5);
  EXPECT_LE(fresh_but_stopped, 6) << "stopped on fresh frames: the stop outlasted the stall";
  EXPECT_EQ(moving_while_stopped, 0);
  EXPECT_GT(pushing_after, 10);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(summary["delivered"].get<bool>());
  // Delivered, the run leaves the robot stopped.
  EXPECT_LT(std::abs(v[0]) + std::abs(v[1]), 0.01);
  EXPECT_LT(std::abs(v[2]), 0.02);
}

// A person crosses the embedded room's corridor ahead of the box while `run`
// pushes it over REST (MJPEG camera, distance sensors polled): the robot
// stops for them, seen through the camera and the sensors alone, and the
// push completes. sim-server's world is the truth: GET /sim/movers says
// whether the person was ever touched (a mover within 1 cm of the robot or
// the object while that one moves towards it) and how close they came.
TEST(EndToEnd, APersonCrossingTheCorridorOverRestIsNeverTouchedAndThePushCompletes) {
  const std::string dir = tempDir("e2e_crossing");
  const std::string crossing = scene("crossing_scene.yaml");
  std::string url;
  const pid_t server = startServer(dir, url, {}, crossing);
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const auto r = run({"run", "--config", crossing, "--robot-url", url, "--camera", url + "/overhead.mjpg",
                      "--headless", "--out", dir + "/run"},
                     dir + "/run.log");
  httplib::Client client(url);
  client.set_read_timeout(5, 0);
  const auto truth = client.Get("/sim/movers");
  kill(server, SIGINT);
  waitFor(server);
  ASSERT_TRUE(truth && truth->status == 200) << "GET /sim/movers";
  const auto t = nlohmann::json::parse(truth->body);
  const auto summary = readJson(dir + "/run/summary.json");
  const std::string telemetry = readFile(dir + "/run/telemetry.csv");
  const long held = [&] {
    long n = 0;
    for (std::size_t at = telemetry.find(",held,"); at != std::string::npos; at = telemetry.find(",held,", at + 1)) ++n;
    return n;
  }();
  std::printf("[measured] person crossing over REST: exit %d, delivered %d, push %.1f s; truth: %d mover(s), "
              "%d contacts, closest %.3f m; %ld ticks held for the mover\n",
              r.code, summary["delivered"].get<bool>(), summary["time_s"].get<double>(), t["movers"].get<int>(),
              t["contacts"].get<int>(), t["min_gap_m"].is_number() ? t["min_gap_m"].get<double>() : -1.0, held);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(summary["delivered"].get<bool>());
  EXPECT_EQ(t["movers"].get<int>(), 1);
  EXPECT_EQ(t["contacts"].get<int>(), 0);
  ASSERT_TRUE(t["min_gap_m"].is_number());
  EXPECT_GT(t["min_gap_m"].get<double>(), 0.0);
}
