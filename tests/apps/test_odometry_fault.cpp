// Impossible odometry stops the push. sim-server serves odometry that goes
// wrong one second after the first motion command (--odometry-fault: a
// lasting 10 m jump, a freeze of every value, a seq counting down), and `run`
// drives it over loopback (and `sim --robot-url`, the same live path): each
// must end in a safe stop (zeros at the robot, nothing after them) and exit
// 3, the message naming what was implausible.
// The time from the fault's start (logged by sim-server on the monotonic
// clock of its command log) to the robot's final stop is printed; the bound
// on it is generous (a loaded machine).
#include <gtest/gtest.h>

#include <optional>
#include <regex>

#include "process.hpp"

using namespace cp::test;

namespace {

/// The monotonic time sim-server logged for the fault's start.
std::optional<double> faultStart(const std::string& server_log) {
  static const std::regex re(R"(odometry fault '[a-z]+' from now on \(seq [0-9]+\) at ([0-9.]+))");
  std::smatch m;
  const std::string text = readFile(server_log);
  if (!std::regex_search(text, m, re)) return std::nullopt;
  return std::stod(m[1]);
}

void pushWithOdometryFault(const std::string& fault, const std::string& named, bool sim_robot_url = false) {
  const std::string dir = tempDir("odometry_" + fault + (sim_robot_url ? "_sim" : ""));
  std::string url;
  const pid_t server = startServer(dir, url, {"--log-level", "debug", "--odometry-fault", fault});
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const std::string server_log = dir + "/server.log";
  const std::vector<std::string> args =
      sim_robot_url ? std::vector<std::string>{"sim", "--config", scene("short_scene.yaml"), "--robot-url", url,
                                               "--headless", "--no-video", "--out", dir + "/run"}
                    : std::vector<std::string>{"run", "--config", scene("short_scene.yaml"), "--robot-url", url,
                                               "--camera", url + "/overhead.mjpg", "--headless", "--out", dir + "/run"};
  const pid_t app = spawn(args, dir + "/run.log");
  // The short push takes about 12 s; bounded at 120 s (then killed: a push
  // that believed its odometry to the end, delivered or not).
  int code = -1;
  for (int i = 0; i < 1200 && code < 0; ++i) {
    int status = 0;
    if (waitpid(app, &status, WNOHANG) == app)
      code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (code < 0) {
    kill(app, SIGKILL);
    waitFor(app);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(server, SIGINT);
  waitFor(server);
  const std::string run_log = readFile(dir + "/run.log");
  const auto t_fault = faultStart(server_log);
  ASSERT_TRUE(t_fault) << "the fault never began (no motion command?)\n" << run_log;
  // The final stop: the first zero after the last motion command.
  const auto cmds = serverCommands(server_log);
  ASSERT_FALSE(cmds.empty());
  std::optional<double> t_stop;
  for (auto it = cmds.rbegin(); it != cmds.rend() && it->zero; ++it) t_stop = it->t;
  std::printf("[measured] odometry fault '%s' (%s): exit %d, the robot's final stop %.0f ms after the fault began\n",
              fault.c_str(), args[0].c_str(), code, t_stop ? (*t_stop - *t_fault) * 1e3 : -1.0);
  EXPECT_EQ(code, 3) << run_log;
  EXPECT_NE(run_log.find(named), std::string::npos) << run_log;
  ASSERT_TRUE(t_stop) << "the last command the robot got was motion";
  // jump and seq: three polls (0.15 s); freeze: frozen_time (1 s) and three ticks.
  EXPECT_LT(*t_stop - *t_fault, 5.0);
}

}  // namespace

TEST(OdometryFault, ALastingTenMetreJumpStopsThePushWithExit3) {
  pushWithOdometryFault("jump", "odometry jumped 10.");
}

TEST(OdometryFault, OdometryFrozenWhileDrivenStopsThePushWithExit3) {
  pushWithOdometryFault("freeze", "odometry frozen at");
}

TEST(OdometryFault, ASeqRunningBackwardsStopsThePushWithExit3) {
  pushWithOdometryFault("backwards", "odometry seq went backwards");
}

TEST(OdometryFault, SimWithRobotUrlStopsOnAJumpToo) {
  pushWithOdometryFault("jump", "odometry jumped 10.", /*sim_robot_url=*/true);
}
