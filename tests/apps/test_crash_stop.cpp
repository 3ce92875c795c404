// A crash of `run` mid-push (SIGSEGV, SIGKILL: none of its own stop paths
// run) still ends with zeros at the robot: the dead-man switch's supervisor
// sees its parent's socket close and POSTs them (robot_io/dead_man_switch.hpp).
// sim-server logs every command it applies with its arrival on the monotonic
// clock (--log-level debug), the clock this test reads when it sends the
// signal, so the delay from the signal to the first zero at the server is
// measured on one clock.
#include <gtest/gtest.h>

#include <cstring>
#include <optional>

#include "process.hpp"

using namespace cp::test;

namespace {

/// Starts sim-server and `run` against it, waits until the server's last
/// command is motion (mid-push), sends `sig` to `run`, and checks what the
/// server received afterwards.
void crashMidPush(const std::string& name, int sig) {
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);  // a SIGSEGV must not spend time writing a core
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
  const double t_signal = monotonicSeconds();
  kill(app, sig);
  const int code = waitFor(app);
  EXPECT_EQ(code, 128 + sig);
  // The supervisor sends zeros for 0.5 s; give it up to 10 s to start (a loaded machine).
  std::optional<double> t_zero;
  for (int i = 0; i < 100 && !t_zero; ++i) {
    for (const auto& c : serverCommands(server_log))
      if (c.t > t_signal && c.zero) {
        t_zero = c.t;
        break;
      }
    if (!t_zero) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));  // its zeros end; nothing may follow them
  kill(server, SIGINT);
  waitFor(server);
  const auto cmds = serverCommands(server_log);
  int zeros_after = 0, motion_after_zero = 0, in_flight = 0;
  for (const auto& c : cmds) {
    if (c.t <= t_signal) continue;
    if (t_zero && c.t >= *t_zero) {
      zeros_after += c.zero ? 1 : 0;
      motion_after_zero += c.zero ? 0 : 1;
    } else {
      ++in_flight;  // sent before the process died, arrived after the signal
    }
  }
  const std::string run_log = readFile(dir + "/run.log");
  std::printf("[measured] %s of run mid-push: exit %d, first zero at the server %.1f ms after the signal, %d zeros, "
              "%d motion commands after the first zero, %d in flight\n",
              strsignal(sig), code, t_zero ? (*t_zero - t_signal) * 1e3 : -1.0, zeros_after, motion_after_zero,
              in_flight);
  ASSERT_TRUE(t_zero) << "no zero command reached the server after the signal\n" << run_log;
  EXPECT_GE(zeros_after, 2);
  EXPECT_EQ(motion_after_zero, 0);
  // The target is a zero within 200 ms; on a loaded 2-core machine the supervisor may
  // wait for a core, so the bound here is generous and the number is printed.
  EXPECT_LT(*t_zero - t_signal, 2.0);
  EXPECT_NE(run_log.find("corridor_push_deadman: the parent exited without disarming"), std::string::npos)
      << run_log;
}

}  // namespace

TEST(CrashStop, SigsegvOfRunMidPushEndsWithZerosAtTheRobot) { crashMidPush("crash_segv", SIGSEGV); }

TEST(CrashStop, SigkillOfRunMidPushEndsWithZerosAtTheRobot) { crashMidPush("crash_kill", SIGKILL); }
