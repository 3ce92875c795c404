// The dead-man switch's supervisor (corridor_push_deadman) is watched by
// `run`: its loss mid-push is a runtime fault. A SIGKILL closes its end of
// the socket pair, seen at the next control tick; a SIGSTOP silences its
// heartbeat, seen once heartbeat_timeout (0.5 s, the REST link_timeout)
// has passed. Either way the push stops (zeros at the robot), the message
// names the supervisor and its pid, and `run` exits 3. sim-server logs each
// command's arrival on the monotonic clock this test reads when it sends
// the signal (as test_crash_stop.cpp), so the delay to the first zero is
// measured on one clock; the bound on it is generous (a loaded machine) and
// the number is printed.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <optional>

#include "process.hpp"

using namespace cp::test;

namespace {

/// The children of `parent` whose command line names corridor_push_deadman.
pid_t supervisorOf(pid_t parent) {
  const std::string tasks = "/proc/" + std::to_string(parent) + "/task";
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator(tasks, ec)) {
    std::istringstream children(readFile(task.path().string() + "/children"));
    for (pid_t child; children >> child;) {
      const std::string cmdline = readFile("/proc/" + std::to_string(child) + "/cmdline");
      if (cmdline.find("corridor_push_deadman") != std::string::npos) return child;
    }
  }
  return -1;
}

/// waitFor, but kills the process after `seconds` (the old behaviour: the
/// push goes on to its end).
int waitWithin(pid_t pid, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  return waitFor(pid);
}

void loseSupervisorMidPush(const std::string& name, int sig) {
  const std::string dir = tempDir(name);
  std::string url;
  const pid_t server = startServer(dir, url, {"--log-level", "debug"});
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const std::string server_log = dir + "/server.log";
  const pid_t app = spawn({"run", "--config", scene("short_scene.yaml"), "--robot-url", url, "--camera",
                           url + "/overhead.mjpg", "--headless", "--out", dir + "/run"},
                          dir + "/run.log");
  const bool moving = waitUntilMidPush([&] { return serverCommands(server_log); });
  ASSERT_TRUE(moving) << "run never drove the robot:\n" << readFile(dir + "/run.log");
  const pid_t supervisor = supervisorOf(app);
  ASSERT_GT(supervisor, 0) << "no corridor_push_deadman among the children of run (pid " << app << ")";

  const double t_signal = monotonicSeconds();
  kill(supervisor, sig);
  const int code = waitWithin(app, 120.0);
  if (sig == SIGSTOP) kill(supervisor, SIGCONT);  // should it still exist (it must not)
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the stop's zeros arrive; nothing may follow
  kill(server, SIGINT);
  waitFor(server);
  // The stop: the first zero after the last motion command (a stale tick may
  // have sent a zero before, and the push moved on).
  std::optional<double> t_zero;
  const auto cmds = serverCommands(server_log);
  for (auto it = cmds.rbegin(); it != cmds.rend() && it->zero; ++it)
    if (it->t > t_signal) t_zero = it->t;
  int motion_after_signal = 0;
  for (const auto& c : cmds) motion_after_signal += c.t > t_signal && !c.zero ? 1 : 0;
  const std::string run_log = readFile(dir + "/run.log");
  std::printf("[measured] %s of the supervisor mid-push: run exit %d, the robot's final stop (first zero after "
              "the last motion) %.1f ms after the signal (one control period at 15 Hz + link_timeout = 567 ms), "
              "%d motion commands in between\n",
              strsignal(sig), code, t_zero ? (*t_zero - t_signal) * 1e3 : -1.0, motion_after_signal);
  EXPECT_EQ(code, 3) << run_log;
  ASSERT_TRUE(t_zero) << "the robot was not stopped after the signal\n" << run_log;
  EXPECT_LT(*t_zero - t_signal, 3.0);
  const std::string named = "corridor_push_deadman (pid " + std::to_string(supervisor) + ") lost";
  EXPECT_NE(run_log.find(named), std::string::npos) << run_log;
  // What check() killed, `run` reaped: no supervisor is left to wake up later.
  bool gone = false;
  for (int i = 0; i < 50 && !gone; ++i) {
    gone = kill(supervisor, 0) != 0;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(gone) << "the supervisor (pid " << supervisor << ") outlived run";
}

}  // namespace

TEST(SupervisorLoss, SigkillOfTheSupervisorMidPushStopsTheRobotAndExits3) {
  loseSupervisorMidPush("supervisor_kill", SIGKILL);
}

TEST(SupervisorLoss, SigstopOfTheSupervisorMidPushStopsTheRobotAndExits3) {
  loseSupervisorMidPush("supervisor_stop", SIGSTOP);
}
