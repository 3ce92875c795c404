// Faults of the robot's web server: the driver reports them, never blocks
// the control loop, and resumes when the server recovers; meanwhile the
// simulated robot has stopped (its command watchdog, like the real one).
#include <gtest/gtest.h>

#include "rest_fixture.hpp"
#include "robot_io/safety_layer.hpp"

using namespace cp::robot_io;
using cp::sim::ServerFault;
using cp::test::eventually;

namespace {

bool unhealthy(const Driver& d) {
  return d.state() == ConnectionState::Degraded || d.state() == ConnectionState::Failed;
}

}  // namespace

class RestFaults : public cp::test::RestFixture,
                   public ::testing::WithParamInterface<ServerFault> {};

TEST_P(RestFaults, CommandFaultIsReportedRobotStopsAndDriverResumes) {
  const ServerFault fault = GetParam();
  RobotinoRestDriver d(restParams());
  const cp::Twist2 cmd{0.2, 0.0, 0.0};
  controlLoop(d, cmd, 0.3);
  ASSERT_EQ(d.state(), ConnectionState::Connected) << d.lastError();
  ASSERT_FALSE(backend_.command().isZero());

  server_->setFault(fault);
  const double worst = controlLoop(d, cmd, 1.2);
  const std::string error = d.lastError();
  std::printf("%s: state %s, error '%s', longest sendVelocity %.3f ms, watchdog stops %ld\n",
              cp::sim::toString(fault), toString(d.state()), error.c_str(), worst * 1e3,
              server_->watchdogStops());
  EXPECT_TRUE(unhealthy(d)) << toString(d.state());
  EXPECT_FALSE(error.empty());
  EXPECT_LT(worst, 0.05) << "the control loop was blocked";
  if (fault != ServerFault::Slow) {
    // No command got through for 1.2 s: the robot stopped itself.
    EXPECT_TRUE(backend_.command().isZero());
    EXPECT_GE(server_->watchdogStops(), 1);
  }

  server_->setFault(ServerFault::None);
  // The loop keeps commanding; the driver reconnects within its backoff.
  EXPECT_TRUE(eventually(
      [&] {
        d.sendVelocity(cmd);
        return d.state() == ConnectionState::Connected && !backend_.command().isZero();
      },
      3.0))
      << toString(d.state()) << " " << d.lastError();
}

INSTANTIATE_TEST_SUITE_P(Faults, RestFaults,
                         ::testing::Values(ServerFault::NoAnswer, ServerFault::Http500,
                                           ServerFault::Slow),
                         [](const auto& info) {
                           switch (info.param) {
                             case ServerFault::NoAnswer: return std::string("NoAnswer");
                             case ServerFault::Http500: return std::string("Http500");
                             case ServerFault::Slow: return std::string("Slow");
                             default: return std::string("Other");
                           }
                         });

using RestFault = cp::test::RestFixture;

TEST_F(RestFault, MalformedOdometryIsReportedAndTheSafetyLayerStopsOnStaleState) {
  RobotinoRestDriver d(restParams());
  SafetyParams sp;
  sp.max_speed = 0.3;
  SafetyLayer safety(d, sp);
  auto tick = [&] {
    const double now = cp::monotonicNow();
    const auto o = d.odometry();
    const double age = o ? now - o->stamp : -1.0;
    return safety.apply({0.2, 0.0, 0.0}, now, age);
  };
  ASSERT_TRUE(eventually([&] { return !tick().isZero() && !backend_.command().isZero(); }, 3.0));

  server_->setFault(ServerFault::MalformedJson);
  // The odometry stops updating: within state_timeout the layer zeros.
  EXPECT_TRUE(eventually([&] { return tick().isZero() && backend_.command().isZero(); }, 2.0));
  EXPECT_EQ(safety.lastVerdict(), SafetyVerdict::StaleState);
  EXPECT_TRUE(unhealthy(d));
  EXPECT_NE(d.lastError().find("malformed JSON"), std::string::npos) << d.lastError();
  std::printf("malformed: state %s, error '%s'\n", toString(d.state()), d.lastError().c_str());

  server_->setFault(ServerFault::None);
  EXPECT_TRUE(eventually([&] { return !tick().isZero() && !backend_.command().isZero(); }, 3.0));
  EXPECT_EQ(d.state(), ConnectionState::Connected) << d.lastError();
}

TEST_F(RestFault, ServerGoneAndBackOnTheSamePort) {
  RobotinoRestDriver d(restParams());
  const cp::Twist2 cmd{0.0, 0.1, 0.3};
  controlLoop(d, cmd, 0.3);
  ASSERT_EQ(d.state(), ConnectionState::Connected) << d.lastError();
  server_->stop();  // connection refused from now on; the robot stops
  const double worst = controlLoop(d, cmd, 1.0);
  EXPECT_EQ(d.state(), ConnectionState::Failed) << toString(d.state());
  EXPECT_TRUE(backend_.command().isZero());
  EXPECT_LT(worst, 0.05);
  std::printf("server gone: state %s, error '%s'\n", toString(d.state()), d.lastError().c_str());
  server_->start();
  EXPECT_TRUE(eventually(
      [&] {
        d.sendVelocity(cmd);
        return d.state() == ConnectionState::Connected && backend_.command().wz == 0.3;
      },
      3.0))
      << d.lastError();
}
