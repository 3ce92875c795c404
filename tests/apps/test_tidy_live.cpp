// `corridor_push run` on a room over real processes: sim-server serving the
// embedded room with three objects and their goals on 127.0.0.1, and `run`
// against it (the REST driver, the MJPEG stream, the real perception, the
// operator's console showing the REST link): every
// object delivered in one run, each object's true final pose (GET
// /sim/objects, the simulator's truth, read by the test only) at its goal;
// the whole run recorded (the camera's frames and the odometry from the
// first look to the last push) and `replay` of that recording running the
// room's perception on it (exit 0, every object seen where it started and
// then at its goal, no push claimed); a server that dies mid-run ends it
// with exit 3 after the robot was stopped; bad input exits 2 naming it.
// Bounded waits only.
#include <Eigen/Core>  // before httplib.h (its <resolv.h> `_res` macro breaks Eigen)
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"
#include "room_link_watch.hpp"

using namespace cp::test;

namespace {

// The goals of kVisionObjects, in its order.
constexpr double kGoals[3][2] = {{2.0, 1.0}, {1.0, 3.4}, {2.7, 3.0}};
constexpr double kGoalTolerance = 0.1;  // m, the embedded scene's (goal_tolerance's default)

nlohmann::json simObjects(const std::string& url) {
  const std::regex re("http://127\\.0\\.0\\.1:([0-9]+)");
  std::smatch m;
  if (!std::regex_search(url, m, re)) return {};
  httplib::Client c("127.0.0.1", std::stoi(m[1]));
  c.set_connection_timeout(5);
  c.set_read_timeout(10);
  const auto res = c.Get("/sim/objects");
  if (!res || res->status != 200) return {};
  return nlohmann::json::parse(res->body);
}

std::vector<std::string> runArgs(const std::string& scene_file, const std::string& url, const std::string& out) {
  return {"run", "--config", scene_file, "--robot-url", url, "--camera", url + "/overhead.mjpg", "--headless",
          "--out", out};
}

// One `run` on the room in scene_file against a sim-server started for it
// (outputs in dir/out, logs in dir): the run's result and wall time, its
// summary.json (null when the run wrote none), the simulator's truth read
// right after the run; the server stopped after that.
struct LiveRun {
  bool server_started = false;
  std::string server_log;  // when the server did not come up
  RunResult r;
  double wall_s = 0.0;
  nlohmann::json summary;
  nlohmann::json truth;
};

// With `console`, the run serves the operator's console (--ui 0, kept up
// after the run until SIGINT) and `link` is the last robot link its state
// showed while the room was tidied (room_link_watch.hpp); wall_s is then
// the time to the console's end.
LiveRun runOverSimServer(const std::string& dir, const std::string& scene_file, bool console = false,
                         RoomLinkWatch* link = nullptr) {
  LiveRun live;
  std::string url;
  const pid_t server = startServer(dir, url, {}, scene_file);
  if (server <= 0) {
    live.server_log = readFile(dir + "/server.log");
    return live;
  }
  live.server_started = true;
  const auto t0 = std::chrono::steady_clock::now();
  if (!console) {
    live.r = run(runArgs(scene_file, url, dir + "/out"), dir + "/run.log");
  } else {
    std::vector<std::string> args = runArgs(scene_file, url, dir + "/out");
    args.insert(args.end(), {"--ui", "0", "--ui-linger", "300"});
    const pid_t app = spawn(args, dir + "/run.log");
    const std::string ui = waitForConsoleUrl(dir + "/run.log");
    if (!ui.empty() && link) *link = watchRoomLink(std::stoi(ui.substr(ui.rfind(':') + 1)));
    kill(app, ui.empty() ? SIGKILL : SIGINT);  // SIGINT ends the review
    live.r.code = waitFor(app);
    live.r.output = readFile(dir + "/run.log");
  }
  live.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (std::filesystem::exists(dir + "/out/summary.json")) live.summary = readJson(dir + "/out/summary.json");
  live.truth = simObjects(url);
  kill(server, SIGINT);
  waitFor(server);
  return live;
}

// Cell `column` of every row after the header of a CSV file, as a number
// (a recording's sidecar `frame,t`: 1; odometry.csv `t,...`: 0).
std::vector<double> csvColumn(const std::string& file, std::size_t column) {
  std::ifstream in(file);
  std::vector<double> v;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csvCells(line);
    if (cells.size() > column) v.push_back(std::stod(cells[column]));
  }
  return v;
}

// The largest step between two stamps in turn (0 for fewer than two).
double largestGap(const std::vector<double>& t) {
  double gap = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) gap = std::max(gap, t[i] - t[i - 1]);
  return gap;
}

// The recording of a room's `run` in `out` covers the run (`time_s` of it,
// summary.json's): the overhead camera's frames and the odometry, from the
// first look to the last push, with no hole longer than the planning
// between two pushes (a few seconds on the shared machine).
void expectTheWholeRunRecorded(const std::string& out, double time_s) {
  ASSERT_TRUE(std::filesystem::exists(out + "/recording.yaml")) << "the room's run made no recording";
  const std::string yaml = readFile(out + "/recording.yaml");
  EXPECT_NE(yaml.find("clock: camera"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("mount: overhead"), std::string::npos) << yaml;
  const std::string video = std::filesystem::exists(out + "/camera.mkv") ? "camera.mkv" : "camera.avi";
  ASSERT_TRUE(std::filesystem::exists(out + "/" + video)) << yaml;
  EXPECT_GT(std::filesystem::file_size(out + "/" + video), 100000u);
  const std::vector<double> frames = csvColumn(out + "/" + video + ".timestamps", 1);
  const std::vector<double> odometry = csvColumn(out + "/odometry.csv", 0);
  ASSERT_GE(frames.size(), 2u);
  ASSERT_GE(odometry.size(), 2u);
  const double frames_span = frames.back() - frames.front(), odometry_span = odometry.back() - odometry.front();
  std::printf("[measured] the room's recording: %zu frames over %.1f s (largest gap %.2f s), %zu odometry samples "
              "over %.1f s (largest gap %.2f s), the run %.1f s\n",
              frames.size(), frames_span, largestGap(frames), odometry.size(), odometry_span, largestGap(odometry),
              time_s);
  // From the first look (before the run's clock starts its first push) to the end.
  EXPECT_GT(frames_span, 0.9 * time_s);
  EXPECT_GT(odometry_span, 0.9 * time_s);
  // The stream's 15 fps, less what a busy encoder drops (a live recording
  // never holds the loop up): at least 2 a second.
  EXPECT_GT(static_cast<double>(frames.size()), 2.0 * time_s) << "fewer than 2 frames a second recorded";
  EXPECT_LT(largestGap(frames), 10.0);
  EXPECT_LT(largestGap(odometry), 10.0);
  for (std::size_t i = 1; i < odometry.size(); ++i)
    ASSERT_GT(odometry[i], odometry[i - 1]) << "odometry.csv row " << i + 1 << ": a stamp written twice";
}

// Where room_replay.csv saw each object (its columns x, y after t and the
// robot's four): how often, first and last.
struct ReplayedTrack {
  int sightings = 0;
  double first[2] = {0, 0}, last[2] = {0, 0};
};
std::vector<ReplayedTrack> replayedTracks(const std::string& file, std::size_t objects) {
  std::vector<ReplayedTrack> tracks(objects);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells = csvCells(line);
    cells.resize(5 + 2 * objects);
    for (std::size_t j = 0; j < objects; ++j) {
      const std::string& x = cells[5 + 2 * j];
      const std::string& y = cells[6 + 2 * j];
      if (x.empty() || y.empty()) continue;
      ReplayedTrack& t = tracks[j];
      t.last[0] = std::stod(x), t.last[1] = std::stod(y);
      if (t.sightings++ == 0) t.first[0] = t.last[0], t.first[1] = t.last[1];
    }
  }
  return tracks;
}

}  // namespace

// The run serves the operator's console (--ui 0): while the room's pushes
// run, the state's `link` names the REST driver, connected, the bumper free;
// the console stays up after the run until SIGINT, and the run's exit is the
// room's (0: delivered). (A one-object room of this first push, box from
// (1.10, 1.0) to (2.0, 1.0), was run for that alone: 16.6 s of both ctest
// slots.)
TEST(TidyLive, ThreeObjectsAreDeliveredOverSimServerWithTheCameraInTheLoop) {
  const std::string dir = tempDir("tidy_live");
  const std::string scene_file = writeTidyScene(dir, kVisionObjects);
  RoomLinkWatch w;
  const LiveRun live = runOverSimServer(dir, scene_file, /*console=*/true, &w);
  ASSERT_TRUE(live.server_started) << live.server_log;
  ASSERT_TRUE(w.ended) << "the console never said the run ended\n" << live.r.output;
  ASSERT_EQ(live.r.code, 0) << live.r.output;
  ASSERT_FALSE(w.link.is_null()) << "the room's console never showed the robot's link\n" << live.r.output;
  EXPECT_EQ(w.link["driver"], "robotino_rest") << w.link.dump();
  EXPECT_EQ(w.link["state"], "connected") << w.link.dump();
  EXPECT_EQ(w.link["bumper"], false) << w.link.dump();
  std::printf("[measured] the room's console over sim-server: the link in %d states polled, last %s\n",
              w.states_with_link, w.link.dump().c_str());
  EXPECT_EQ(live.summary["objects_total"], 3);
  EXPECT_EQ(live.summary["objects_delivered"], 3);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/tidy.csv"));
  ASSERT_TRUE(live.truth.contains("objects")) << live.truth.dump();
  ASSERT_EQ(live.truth["objects"].size(), 3u);
  double worst = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& o = live.truth["objects"][i];
    const double e = std::hypot(o["centre"][0].get<double>() - kGoals[i][0], o["centre"][1].get<double>() - kGoals[i][1]);
    worst = std::max(worst, e);
    EXPECT_LT(e, kGoalTolerance) << "object " << i << ": " << o.dump();
  }
  std::printf("[measured] run on the room over sim-server: exit %d, %d of 3 delivered in %.1f s (wall %.1f s), "
              "robot path %.2f m, worst true distance to a goal %.3f m\n",
              live.r.code, live.summary["objects_delivered"].get<int>(), live.summary["time_s"].get<double>(),
              live.wall_s, live.summary["robot_path_m"].get<double>(), worst);

  // The same run, recorded whole (`run` records by default), and replayed:
  // the room's perception on the recording, each object seen where it
  // started and, at the end, at its goal; no push is claimed.
  expectTheWholeRunRecorded(dir + "/out", live.summary["time_s"].get<double>());
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult replay = run({"replay", "--config", scene_file, "--video", dir + "/out", "--headless", "--out",
                                dir + "/replay"},
                               dir + "/replay.log");
  const double replay_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(replay.code, 0) << replay.output;
  EXPECT_NE(replay.output.find("the pushes are not replayed"), std::string::npos) << replay.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/replay/summary.json")) << "replay claimed a push of the room";
  const std::vector<ReplayedTrack> tracks = replayedTracks(dir + "/replay/room_replay.csv", 3);
  constexpr double kStarts[3][2] = {{1.10, 1.0}, {1.0, 2.6}, {2.0, 3.0}};  // kVisionObjects'
  for (std::size_t j = 0; j < 3; ++j) {
    const ReplayedTrack& t = tracks[j];
    ASSERT_GT(t.sightings, 3) << "object " << j << " hardly seen on replay\n" << replay.output;
    EXPECT_LT(std::hypot(t.first[0] - kStarts[j][0], t.first[1] - kStarts[j][1]), kGoalTolerance) << "object " << j;
    EXPECT_LT(std::hypot(t.last[0] - kGoals[j][0], t.last[1] - kGoals[j][1]), kGoalTolerance) << "object " << j;
  }
  std::printf("[measured] replay of the room's recording: exit %d in %.1f s wall, sightings %d, %d, %d\n",
              replay.code, replay_wall, tracks[0].sightings, tracks[1].sightings, tracks[2].sightings);
}

TEST(TidyLive, AnObjectTheReceptacleTookAwayIsNotLookedForAgain) {
  // The box bound for a receptacle that takes objects away (the server
  // removes it once it rests inside), then the crate to its own goal: the
  // look before the crate's push must not want the box, gone from the
  // camera's view.
  const std::string dir = tempDir("tidy_live_take_away");
  const std::string scene_file = writeTidyScene(dir, R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0]}
  - {tag: 3, name: crate, object: large_box, start: [2.0, 3.0], goal: [2.7, 3.0]}
receptacle: {rectangle: [1.6, 0.6, 2.4, 1.4], takes_away: true}
)");
  const LiveRun live = runOverSimServer(dir, scene_file);
  ASSERT_TRUE(live.server_started) << live.server_log;
  ASSERT_EQ(live.r.code, 0) << live.r.output;
  EXPECT_EQ(live.summary["objects_delivered"], 2);
  ASSERT_TRUE(live.truth.contains("objects")) << live.truth.dump();
  ASSERT_EQ(live.truth["objects"].size(), 2u);
  EXPECT_TRUE(live.truth["objects"][0]["removed"].get<bool>()) << live.truth.dump();
  const nlohmann::json& crate = live.truth["objects"][1];
  const double e = std::hypot(crate["centre"][0].get<double>() - 2.7, crate["centre"][1].get<double>() - 3.0);
  EXPECT_LT(e, kGoalTolerance) << crate.dump();
  std::printf("[measured] box taken away by the receptacle, crate %.3f m from its goal, %.1f s\n", e,
              live.summary["time_s"].get<double>());
}

TEST(TidyLive, TheServerDyingMidRunStopsTheRobotAndExitsThree) {
  const std::string dir = tempDir("tidy_live_fault");
  const std::string scene_file = writeTidyScene(dir, kVisionObjects);
  std::string url;
  const pid_t server = startServer(dir, url, {"--log-level", "debug"}, scene_file);
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const pid_t app = spawn(runArgs(scene_file, url, dir + "/out"), dir + "/run.log");
  // The first push under way (motion commands at the server), then the
  // server killed.
  const bool moving = waitUntilMidPush([&] { return serverCommands(dir + "/server.log"); });
  kill(server, SIGKILL);
  waitFor(server);
  const auto t0 = std::chrono::steady_clock::now();
  const int code = waitFor(app);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string log = readFile(dir + "/run.log");
  std::printf("[measured] run on the room exited %d, %.1f s after the server died\n", code, took);
  ASSERT_TRUE(moving) << log;
  EXPECT_EQ(code, 3) << log;
  // The watcher that found the fault commands the stop, then logs it as
  // "run: robot unreachable: ..."; the room's result says the same.
  EXPECT_NE(log.find("run: robot unreachable"), std::string::npos) << log;
  ASSERT_TRUE(std::filesystem::exists(dir + "/out/summary.json")) << log;
  const nlohmann::json j = readJson(dir + "/out/summary.json");
  EXPECT_TRUE(j["runtime_fault"].get<bool>()) << j.dump();
  EXPECT_LT(j["objects_delivered"].get<int>(), 3);
}

TEST(TidyLive, AnObjectTheCameraDoesNotSeeEndsTheRunWithExitThreeNamingIt) {
  // The tin's top (0.12 m across) is smaller than the room's 0.16 m tags:
  // its tag is cut at the top's edge and never decoded, so the first look
  // at the room misses it.
  const std::string dir = tempDir("tidy_live_unseen");
  const std::string scene_file = writeTidyScene(dir, R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.0, 1.0]}
  - {tag: 2, name: tin, object: small_cylinder, start: [1.0, 2.6], goal: [1.0, 3.4]}
)");
  const LiveRun live = runOverSimServer(dir, scene_file);
  ASSERT_TRUE(live.server_started) << live.server_log;
  const RunResult& r = live.r;
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("object 'tin' (tag 2) not seen by the overhead camera"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("tidy: push 0"), std::string::npos) << "pushed with an object unseen:\n" << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir + "/out/summary.json")) << r.output;
  const nlohmann::json j = readJson(dir + "/out/summary.json");
  EXPECT_TRUE(j["runtime_fault"].get<bool>()) << j.dump();
  EXPECT_NE(j["fault"].get<std::string>().find("'tin'"), std::string::npos) << j.dump();
  EXPECT_EQ(j["objects_delivered"], 0);
}

TEST(TidyLive, BadInputExitsTwoNamingIt) {
  const std::string dir = tempDir("tidy_live_bad");
  const std::string scene_file = writeTidyScene(dir, kVisionObjects);
  // No robot over REST: the scene's robot.driver is the simulator's.
  auto r = run({"run", "--config", scene_file, "--camera", "/nonexistent.mjpg", "--out", dir + "/o1"},
               dir + "/log1.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("robot.driver: 'sim': a room is tidied live over REST only"), std::string::npos)
      << r.output;
  // A room has no one goal.
  r = run({"run", "--config", scene_file, "--goal", "1", "1", "--out", dir + "/o2"}, dir + "/log2.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--goal: " + scene_file + " is a room (objects:)"), std::string::npos) << r.output;
  // An object without a goal in a room without a receptacle.
  const std::string no_goal =
      writeTidyScene(dir, "objects:\n  - {tag: 1, name: stray, object: large_box, start: [1.1, 1.0]}\n");
  r = run({"run", "--config", no_goal, "--out", dir + "/o3"}, dir + "/log3.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("objects[0].goal: missing (and the scene has no receptacle"), std::string::npos)
      << r.output;
}
