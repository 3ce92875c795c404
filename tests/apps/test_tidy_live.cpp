// `corridor_push run` on a room over real processes: sim-server serving the
// embedded room with three objects and their goals on 127.0.0.1, and `run`
// against it (the REST driver, the MJPEG stream, the real perception): every
// object delivered in one run, each object's true final pose (GET
// /sim/objects, the simulator's truth, read by the test only) at its goal;
// a server that dies mid-run ends it with exit 3 after the robot was
// stopped; bad input exits 2 naming it. Bounded waits only.
#include <Eigen/Core>  // before httplib.h (its <resolv.h> `_res` macro breaks Eigen)
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <cmath>
#include <regex>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"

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

LiveRun runOverSimServer(const std::string& dir, const std::string& scene_file) {
  LiveRun live;
  std::string url;
  const pid_t server = startServer(dir, url, {}, scene_file);
  if (server <= 0) {
    live.server_log = readFile(dir + "/server.log");
    return live;
  }
  live.server_started = true;
  const auto t0 = std::chrono::steady_clock::now();
  live.r = run(runArgs(scene_file, url, dir + "/out"), dir + "/run.log");
  live.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (std::filesystem::exists(dir + "/out/summary.json")) live.summary = readJson(dir + "/out/summary.json");
  live.truth = simObjects(url);
  kill(server, SIGINT);
  waitFor(server);
  return live;
}

}  // namespace

TEST(TidyLive, ThreeObjectsAreDeliveredOverSimServerWithTheCameraInTheLoop) {
  const std::string dir = tempDir("tidy_live");
  const std::string scene_file = writeTidyScene(dir, kVisionObjects);
  const LiveRun live = runOverSimServer(dir, scene_file);
  ASSERT_TRUE(live.server_started) << live.server_log;
  ASSERT_EQ(live.r.code, 0) << live.r.output;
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
