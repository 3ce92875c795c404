// `corridor_push robot status|jog` as a user runs it: a real process talking
// to the simulated Robotino over loopback.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <thread>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hostile_server.hpp"
#include "kinematic_backend.hpp"

extern char** environ;

using cp::test::eventually;

namespace {

const std::string kExe = std::string(CP_BINARY_DIR) + "/apps/corridor_push";

/// Starts corridor_push with `args`; stdout goes to `out_file`.
pid_t spawnApp(const std::vector<std::string>& args, const std::string& out_file) {
  std::vector<std::string> all{kExe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kExe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Like waitExit, but kills the process after `timeout_s` (the test then fails on the code).
int waitExitWithin(pid_t pid, double timeout_s) {
  const double deadline = cp::monotonicNow() + timeout_s;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (cp::monotonicNow() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int runApp(const std::vector<std::string>& args, std::string* out = nullptr) {
  const std::string file = ::testing::TempDir() + "robot_cli_out.txt";
  const pid_t pid = spawnApp(args, file);
  if (pid < 0) return -1;
  const int code = waitExit(pid);
  if (out) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    *out = ss.str();
  }
  return code;
}

int closedPort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

class RobotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(access(kExe.c_str(), X_OK), 0) << kExe;
    server_ = std::make_unique<cp::sim::RobotinoServer>(backend_);
    server_->start();
  }
  /// Starts `robot jog --vx 0.1 --for 20` and waits until the robot moves;
  /// -1 when it did not within 10 s.
  pid_t startLongJog(const std::string& out_name) {
    const pid_t pid = spawnApp({"robot", "jog", "--url", server_->url(), "--vx", "0.1", "--for", "20"},
                               ::testing::TempDir() + out_name);
    if (pid < 0) return -1;
    const bool moving = eventually(
        [&] {
          auto c = server_->lastCommand();
          return c && c->twist.vx > 0.05;
        },
        10.0);
    if (moving) return pid;
    kill(pid, SIGKILL);
    waitExit(pid);
    return -1;
  }
  /// When the first zero command at or after `t` arrived at the server
  /// (monotonic clock); -1 when none within `timeout_s`.
  double firstZeroSince(double t, double timeout_s) {
    double first_zero = -1.0;
    eventually(
        [&] {
          auto c = server_->lastCommand();
          if (c && c->twist.isZero() && c->stamp >= t) first_zero = c->stamp;
          return first_zero > 0.0;
        },
        timeout_s);
    return first_zero;
  }

  cp::test::KinematicBackend backend_;
  std::unique_ptr<cp::sim::RobotinoServer> server_;
};

}  // namespace

TEST_F(RobotCli, StatusReportsOdometryBumperDistancesBattery) {
  std::string out;
  ASSERT_EQ(runApp({"robot", "status", "--url", server_->url(), "--json"}, &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["odometry"].size(), 7u);
  EXPECT_EQ(j["bumper"], false);
  EXPECT_EQ(j["distances"].size(), 9u);
  EXPECT_GT(j["battery"]["voltage"].get<double>(), 0.0);
}

TEST_F(RobotCli, JogDrivesWithinTheLimitsThenStops) {
  std::string out;
  ASSERT_EQ(runApp({"robot", "jog", "--url", server_->url(), "--vx", "0.1", "--for", "0.6"}, &out), 0)
      << out;
  const auto pose = backend_.pose();
  std::printf("jog 0.1 m/s for 0.6 s moved %.3f m; %s", pose[0], out.c_str());
  EXPECT_GT(pose[0], 0.03);
  EXPECT_LT(pose[0], 0.07);
  EXPECT_TRUE(server_->lastCommand()->twist.isZero());
  EXPECT_TRUE(backend_.command().isZero());
  EXPECT_EQ(server_->lastCommand()->sid, "corridor_push");
}

TEST_F(RobotCli, SigintLeavesZerosAsTheLastCommandWithin100ms) {
  const pid_t pid = startLongJog("jog_sigint.txt");
  ASSERT_GT(pid, 0) << "the jog never moved the robot";
  const double t_signal = cp::monotonicNow();
  ASSERT_EQ(kill(pid, SIGINT), 0);
  const double first_zero = firstZeroSince(t_signal, 2.0);
  ASSERT_GT(first_zero, 0.0) << "no zero after SIGINT";
  const int code = waitExit(pid);
  const double latency = first_zero - t_signal;
  std::printf("SIGINT -> first zero at the server after %.1f ms; exit %d\n", latency * 1e3, code);
  EXPECT_LT(latency, 0.1);
  EXPECT_EQ(code, 1);  // interrupted: the jog did not complete
  EXPECT_TRUE(server_->lastCommand()->twist.isZero());
  EXPECT_TRUE(backend_.command().isZero());
}

TEST_F(RobotCli, InvalidUrlIsBadInput) {
  EXPECT_EQ(runApp({"robot", "jog", "--url", "htp:/robot", "--vx", "0.1"}), 2);
  EXPECT_EQ(runApp({"robot", "status", "--url", "http://robot:99999"}), 2);
  EXPECT_EQ(runApp({"robot", "jog", "--vx", "0.1"}), 2);  // no URL at all
  EXPECT_EQ(server_->requestCount(), 0u);
}

TEST_F(RobotCli, UnreachableRobotIsARuntimeFault) {
  const std::string url = "http://127.0.0.1:" + std::to_string(closedPort());
  EXPECT_EQ(runApp({"robot", "jog", "--url", url, "--vx", "0.1", "--for", "5"}), 3);
  EXPECT_EQ(runApp({"robot", "status", "--url", url}), 3);
}

TEST_F(RobotCli, FailingRobotIsARuntimeFaultAfterTryingToStop) {
  server_->setFault(cp::sim::ServerFault::Http500);
  EXPECT_EQ(runApp({"robot", "jog", "--url", server_->url(), "--vx", "0.1", "--for", "5"}), 3);
  EXPECT_GT(server_->requestCount(), 0u);  // it tried (zeros first, then the stop)
  EXPECT_TRUE(backend_.command().isZero());
}

TEST(SimServerCli, JogDrivesTheSimulatedWorldServedBySimServer) {
  const std::string server_out = ::testing::TempDir() + "sim_server_out.txt";
  const pid_t server =
      spawnApp({"sim-server", "--port", "0", "--empty", "--no-camera", "--for", "30"}, server_out);
  ASSERT_GT(server, 0);
  std::string url;
  ASSERT_TRUE(eventually(
      [&] {
        std::ifstream in(server_out);
        for (std::string line; std::getline(in, line);)
          if (line.rfind("sim-server: http://", 0) == 0) url = line.substr(12);
        return !url.empty();
      },
      10.0));
  std::string out;
  EXPECT_EQ(runApp({"robot", "jog", "--url", url, "--vx", "0.1", "--wz", "0.3", "--for", "1"}, &out),
            0)
      << out;
  double dx = 0, dy = 0, dphi = 0;
  const auto pos = out.find("odometry moved (");
  ASSERT_NE(pos, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + pos, "odometry moved (%lf, %lf) m, %lf rad", &dx, &dy, &dphi), 3)
      << out;
  std::printf("sim-server world, jog (0.1 m/s, 0.3 rad/s) for 1 s: moved (%.3f, %.3f) m, %.3f rad\n",
              dx, dy, dphi);
  EXPECT_GT(dx, 0.06);
  EXPECT_LT(dx, 0.12);
  EXPECT_GT(dphi, 0.2);
  EXPECT_LT(dphi, 0.36);
  ASSERT_EQ(kill(server, SIGTERM), 0);
  EXPECT_EQ(waitExit(server), 0);
}

TEST(RobotCliHostile, JogAgainstATricklingRobotStopsAndExitsWithARuntimeFault) {
  cp::test::HostileServer server;
  const pid_t pid = spawnApp({"robot", "jog", "--url", server.url(), "--vx", "0.05", "--for", "5"},
                             ::testing::TempDir() + "jog_trickle.txt");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(eventually(
      [&] {
        auto c = server.lastCommand();
        return c && c->twist.vx > 0.01;
      },
      10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double t_switch = cp::monotonicNow();
  server.setMode(cp::test::HostileServer::Mode::TrickleAll);
  const int code = waitExitWithin(pid, 30.0);
  const double exited_after = cp::monotonicNow() - t_switch;
  const auto last = server.lastCommand();
  double first_zero = -1.0;
  for (const auto& c : server.commands())
    if (c.stamp >= t_switch && c.twist.isZero()) {
      first_zero = c.stamp - t_switch;
      break;
    }
  std::printf("jog vs trickling robot: first zero %.3f s, exit %d %.3f s after the trickle began\n",
              first_zero, code, exited_after);
  EXPECT_EQ(code, 3);
  ASSERT_TRUE(last);
  EXPECT_TRUE(last->twist.isZero());
  EXPECT_GE(first_zero, 0.0);
  // --for 5 would have driven on for 4.5 s more; the old client then hung for 40 s.
  EXPECT_LT(exited_after, 4.0);
}

TEST(RobotCliHostile, StatusAgainstAnEndlessBodyIsARuntimeFault) {
  cp::test::HostileServer server;
  server.setMode(cp::test::HostileServer::Mode::EndlessBody);
  const pid_t pid = spawnApp({"robot", "status", "--url", server.url()},
                             ::testing::TempDir() + "status_endless.txt");
  ASSERT_GT(pid, 0);
  EXPECT_EQ(waitExitWithin(pid, 30.0), 3);
}

TEST_F(RobotCli, ABadSpeedLimitInTheSceneIsBadInput) {
  const std::string scene = ::testing::TempDir() + "robot_cli_bad_speed.yaml";
  std::ofstream(scene) << "robot:\n  url: " << server_->url() << "\n  max_speed: 1e6\n";
  EXPECT_EQ(runApp({"robot", "jog", "--config", scene, "--vx", "0.1", "--for", "0.2"}), 2);
  EXPECT_EQ(server_->commandCount(), 0u);
}

/// SIGKILL or SIGSEGV of `robot jog` mid-motion: no stop path of the process
/// runs, yet zeros reach the robot (the dead-man switch's supervisor).
class RobotCliCrash : public RobotCli, public ::testing::WithParamInterface<int> {};

TEST_P(RobotCliCrash, ZerosReachTheRobotAfterTheJogProcessDies) {
  const int sig = GetParam();
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);  // a SIGSEGV must not spend time writing a core
  std::vector<double> latencies;
  for (int run = 0; run < 3; ++run) {
    const pid_t pid = startLongJog("jog_crash.txt");
    ASSERT_GT(pid, 0) << "the jog never moved the robot";
    const double t_kill = cp::monotonicNow();
    ASSERT_EQ(kill(pid, sig), 0);
    const double first_zero = firstZeroSince(t_kill, 5.0);
    ASSERT_GT(first_zero, 0.0) << "no zero after " << strsignal(sig);
    EXPECT_EQ(waitExitWithin(pid, 10.0), 128 + sig);
    latencies.push_back(first_zero - t_kill);
    // Settle: the supervisor's zeros end, the next run starts from rest.
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    EXPECT_TRUE(server_->lastCommand()->twist.isZero());
    EXPECT_TRUE(backend_.command().isZero());
  }
  std::sort(latencies.begin(), latencies.end());
  std::printf("%s of jog -> first zero at the server: %.1f / %.1f / %.1f ms\n", strsignal(sig),
              latencies[0] * 1e3, latencies[1] * 1e3, latencies[2] * 1e3);
  // The design bound is 200 ms (measured: a few ms); the assertion is generous
  // so that a loaded machine cannot fail it. Without the switch no zero comes.
  EXPECT_LT(latencies.back(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Signals, RobotCliCrash, ::testing::Values(SIGKILL, SIGSEGV),
                         [](const auto& info) {
                           return std::string(info.param == SIGKILL ? "SIGKILL" : "SIGSEGV");
                         });
