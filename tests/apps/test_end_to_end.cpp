// The whole product over real processes: `sim-server` on loopback and
// `corridor_push run` against it (REST driver, MJPEG camera, vision).
#include <gtest/gtest.h>

#include <regex>

#include "process.hpp"

using namespace cp::test;

namespace {
/// Starts sim-server on a free port; returns its pid and URL.
pid_t startServer(const std::string& dir, std::string& url) {
  const std::string log = dir + "/server.log";
  const pid_t pid = spawn({"sim-server", "--config", scene("short_scene.yaml"), "--port", "0", "--fps", "15"}, log);
  const std::regex re("sim-server: (http://127\\.0\\.0\\.1:[0-9]+)");
  for (int i = 0; i < 300; ++i) {
    std::smatch m;
    const std::string text = readFile(log);
    if (std::regex_search(text, m, re)) {
      url = m[1];
      return pid;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitFor(pid);
  return -1;
}
}  // namespace

TEST(EndToEnd, RunAgainstSimServerDeliversAndLeavesTheRobotStopped) {
  const std::string dir = tempDir("e2e_run");
  std::string url;
  const pid_t server = startServer(dir, url);
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const auto r = run({"run", "--config", scene("short_scene.yaml"), "--robot-url", url, "--camera",
                      url + "/overhead.mjpg", "--headless", "--out", dir + "/run"},
                     dir + "/run.log");
  const auto status = run({"robot", "status", "--url", url, "--json"}, dir + "/status.log");
  kill(server, SIGINT);
  waitFor(server);
  const auto summary = readJson(dir + "/run/summary.json");
  std::printf("[measured] run: exit %d, delivered %d, time %.1f s, final error %.3f m\n", r.code,
              summary["delivered"].get<bool>(), summary["time_s"].get<double>(),
              summary["final_error_m"].get<double>());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(summary["delivered"].get<bool>());
  ASSERT_EQ(status.code, 0) << status.output;
  const auto j = nlohmann::json::parse(status.output.substr(status.output.find('{')));
  const auto odo = j["odometry"];
  std::printf("[measured] robot velocity after the run: %.4f %.4f %.4f\n", odo[3].get<double>(),
              odo[4].get<double>(), odo[5].get<double>());
  EXPECT_LT(std::abs(odo[3].get<double>()) + std::abs(odo[4].get<double>()), 0.01);
  EXPECT_LT(std::abs(odo[5].get<double>()), 0.02);
}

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
