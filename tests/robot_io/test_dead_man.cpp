// The dead-man switch's supervisor process against a simulated Robotino on
// loopback: a clean disarm sends nothing; letting go without a disarm (as a
// crash does) brings zeros at once; a missing supervisor is a clear error.
// The supervisor is watched in turn: its heartbeats keep check() quiet, a
// SIGKILL shows at the next check, a SIGSTOP once heartbeat_timeout passed.
// (The crash of a real process, SIGKILL and SIGSEGV of `robot jog`, is in
// test_robot_cli.cpp.)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <optional>
#include <thread>

#include "core/errors.hpp"
#include "kinematic_backend.hpp"
#include "robot_io/dead_man_switch.hpp"
#include "robot_io/robotino_client.hpp"

using namespace cp::robot_io;
using cp::test::eventually;

namespace {

class DeadMan : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<cp::sim::RobotinoServer>(backend_);
    server_->start();
  }
  DeadManParams params() const {
    DeadManParams p;
    p.url = server_->url();
    p.sid = "deadman-test";
    p.supervisor = CP_DEADMAN_EXE;
    return p;
  }
  /// A motion command, as the crashed process would have left it.
  void move() {
    ClientParams client_params;
    client_params.sid = "deadman-test";
    RobotinoClient client(parseRobotinoUrl(server_->url()), client_params);
    std::string error;
    ASSERT_TRUE(client.postOmnidrive({0.2, 0, 0}, error)) << error;
    ASSERT_FALSE(backend_.command().isZero());
  }
  cp::test::KinematicBackend backend_;
  std::unique_ptr<cp::sim::RobotinoServer> server_;
};

}  // namespace

TEST_F(DeadMan, ACleanDisarmSendsNothing) {
  DeadManSwitch sw(params());
  ASSERT_TRUE(sw.armed());
  const int pid = sw.pid();
  ASSERT_GT(pid, 0);
  move();
  const std::size_t before = server_->commandCount();
  sw.disarm();
  EXPECT_FALSE(sw.armed());
  EXPECT_EQ(sw.pid(), -1);                      // reaped
  EXPECT_EQ(kill(pid, 0), -1);                  // gone
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(server_->commandCount(), before);  // not a single zero
}

TEST_F(DeadMan, LettingGoWithoutDisarmBringsZerosAtOnce) {
  std::vector<double> latencies;
  for (int run = 0; run < 3; ++run) {
    DeadManSwitch sw(params());
    move();
    const double t_trip = cp::monotonicNow();
    sw.trip();
    double first = -1.0;
    ASSERT_TRUE(eventually(
        [&] {
          auto c = server_->lastCommand();
          if (c && c->twist.isZero() && c->stamp >= t_trip) first = c->stamp;
          return first > 0.0;
        },
        5.0));
    latencies.push_back(first - t_trip);
    EXPECT_TRUE(backend_.command().isZero());
    EXPECT_EQ(server_->lastCommand()->sid, "deadman-test");
  }
  std::sort(latencies.begin(), latencies.end());
  std::printf("dead-man trip -> first zero at the server: %.1f / %.1f / %.1f ms\n",
              latencies[0] * 1e3, latencies[1] * 1e3, latencies[2] * 1e3);
  // It keeps sending zeros for zero_duration (0.5 s at 20 Hz): several arrive.
  const auto times = server_->commandTimes();
  EXPECT_GE(times.size(), 3u + 3u * 5u);
}

TEST_F(DeadMan, TheDestructorTripsWhenNotDisarmed) {
  {
    DeadManSwitch sw(params());
    move();
  }  // waits for the supervisor to finish its zeros
  EXPECT_TRUE(server_->lastCommand()->twist.isZero());
  EXPECT_TRUE(backend_.command().isZero());
}

TEST_F(DeadMan, AMissingSupervisorIsAClearError) {
  DeadManParams p = params();
  p.supervisor = "/nonexistent/corridor_push_deadman";
  try {
    DeadManSwitch sw(p);
    FAIL() << "armed without a supervisor";
  } catch (const cp::RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/corridor_push_deadman"), std::string::npos)
        << e.what();
  }
  p = params();
  p.url = "http://";
  EXPECT_THROW(DeadManSwitch{p}, cp::InputError);
  p = params();
  p.zero_duration = -1;
  EXPECT_THROW(DeadManSwitch{p}, cp::InputError);
}

TEST_F(DeadMan, HeartbeatsKeepAWatchedSupervisorFromBeingLost) {
  DeadManParams p = params();
  p.heartbeat_timeout = 1.0;
  DeadManSwitch sw(p);
  move();
  const std::size_t before = server_->commandCount();
  // Three timeouts long: without heartbeats it would be lost after the first.
  const double until = cp::monotonicNow() + 3.0;
  int checks = 0;
  while (cp::monotonicNow() < until) {
    const auto lost = sw.check();
    ASSERT_FALSE(lost) << *lost;
    ++checks;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GT(checks, 10);
  EXPECT_TRUE(sw.armed());
  sw.disarm();  // still a clean disarm after the heartbeats: nothing sent
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(server_->commandCount(), before);
}

TEST_F(DeadMan, AKilledSupervisorIsLostAtTheNextCheckNamingItsPid) {
  DeadManSwitch sw(params());
  const int pid = sw.pid();
  ASSERT_FALSE(sw.check());
  const double t_kill = cp::monotonicNow();
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  std::optional<std::string> lost;
  ASSERT_TRUE(eventually([&] { return (lost = sw.check()).has_value(); }, 5.0));
  const double seen = cp::monotonicNow() - t_kill;
  std::printf("[measured] SIGKILL of the supervisor seen by check() after %.1f ms: %s\n", seen * 1e3, lost->c_str());
  EXPECT_NE(lost->find("corridor_push_deadman"), std::string::npos) << *lost;
  EXPECT_NE(lost->find("pid " + std::to_string(pid)), std::string::npos) << *lost;
  EXPECT_NE(lost->find("closed its end"), std::string::npos) << *lost;
  EXPECT_FALSE(sw.armed());
  EXPECT_EQ(sw.check(), lost);  // the same on every later call
  // Long before the heartbeat timeout: the closed socket, not the silence.
  EXPECT_LT(seen, 5.0);
}

TEST_F(DeadMan, AStoppedSupervisorIsLostAfterTheHeartbeatTimeoutAndKilled) {
  DeadManParams p = params();
  p.heartbeat_timeout = 0.4;
  int pid = -1;
  {
    DeadManSwitch sw(p);
    pid = sw.pid();
    ASSERT_FALSE(sw.check());
    const double t_sig = cp::monotonicNow();
    ASSERT_EQ(kill(pid, SIGSTOP), 0);
    std::optional<std::string> lost;
    ASSERT_TRUE(eventually([&] { return (lost = sw.check()).has_value(); }, 10.0));
    const double seen = cp::monotonicNow() - t_sig;
    std::printf("[measured] SIGSTOP of the supervisor seen by check() after %.0f ms (heartbeat_timeout %.0f ms): "
                "%s\n", seen * 1e3, p.heartbeat_timeout * 1e3, lost->c_str());
    EXPECT_NE(lost->find("pid " + std::to_string(pid)), std::string::npos) << *lost;
    EXPECT_NE(lost->find("no heartbeat"), std::string::npos) << *lost;
    // Its last beat came before the stop: the silence is at least the timeout
    // less one heartbeat period (20 ms of slack for the clock reads).
    EXPECT_GE(seen, p.heartbeat_timeout - p.heartbeat_period - 0.02);
    EXPECT_FALSE(sw.armed());
  }  // reaps what check() killed
  EXPECT_EQ(kill(pid, 0), -1);  // the stopped supervisor is gone, it cannot wake up later
  // Nothing reached the robot from it.
  EXPECT_EQ(server_->commandCount(), 0u);
}

TEST(DeadManPath, TheDefaultSupervisorSitsNextToThisExecutable) {
  const auto path = DeadManSwitch::defaultSupervisorPath();
  EXPECT_EQ(path.filename(), "corridor_push_deadman");
  EXPECT_EQ(path.parent_path(), std::filesystem::read_symlink("/proc/self/exe").parent_path());
}
