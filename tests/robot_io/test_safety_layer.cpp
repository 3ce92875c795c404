// The safety layer: limits, stale-input zeros, bumper, latched stops.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "fake_driver.hpp"
#include "robot_io/safety_layer.hpp"

using namespace cp::robot_io;
using cp::Twist2;

namespace {

SafetyParams params() {
  SafetyParams p;
  p.max_speed = 0.3;
  p.max_angular_speed = 1.0;
  p.max_linear_accel = 1.0;
  p.max_angular_accel = 2.0;
  p.command_timeout = 0.25;
  p.state_timeout = 0.3;
  return p;
}

/// Ramps up to a steady command over enough 20 ms ticks.
Twist2 settle(SafetyLayer& s, const Twist2& cmd, double& t) {
  Twist2 out;
  for (int i = 0; i < 100; ++i, t += 0.02) out = s.apply(cmd, t, 0.0);
  return out;
}

}  // namespace

TEST(SafetyLayer, PassesAnInRangeCommandOnceRampedAndSendsWhatItReturns) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 10.0;
  const Twist2 out = settle(s, {0.2, -0.1, 0.5}, t);
  EXPECT_NEAR(out.vx, 0.2, 1e-12);
  EXPECT_NEAR(out.vy, -0.1, 1e-12);
  EXPECT_NEAR(out.wz, 0.5, 1e-12);
  EXPECT_EQ(s.lastVerdict(), SafetyVerdict::Passed);
  EXPECT_DOUBLE_EQ(d.last().vx, out.vx);
}

TEST(SafetyLayer, ClampsSpeedKeepingTheDirection) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  const Twist2 out = settle(s, {0.6, 0.8, -5.0}, t);  // |v| = 1.0
  EXPECT_NEAR(std::hypot(out.vx, out.vy), 0.3, 1e-9);
  EXPECT_NEAR(out.vy / out.vx, 0.8 / 0.6, 1e-9);
  EXPECT_NEAR(out.wz, -1.0, 1e-12);
  EXPECT_EQ(s.lastVerdict(), SafetyVerdict::Limited);
}

TEST(SafetyLayer, LimitsAcceleration) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 5.0;
  s.apply({0.0, 0.0, 0.0}, t, 0.0);
  t += 0.02;
  const Twist2 out = s.apply({0.3, 0.0, 1.0}, t, 0.0);
  EXPECT_NEAR(out.vx, 1.0 * 0.02, 1e-12);  // max_linear_accel * dt
  EXPECT_NEAR(out.wz, 2.0 * 0.02, 1e-12);  // max_angular_accel * dt
  // Slowing down is ramped too (smooth controller commands).
  settle(s, {0.3, 0.0, 0.0}, t);
  const Twist2 slower = s.apply({0.0, 0.0, 0.0}, t, 0.0);
  EXPECT_NEAR(slower.vx, 0.3 - 1.0 * 0.02, 1e-9);
}

TEST(SafetyLayer, FirstCommandRampsFromZero) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  const Twist2 out = s.apply({0.3, 0.0, 0.0}, 1.0, 0.0);
  EXPECT_EQ(out.vx, 0.0);
}

TEST(SafetyLayer, StaleStateGivesZerosImmediately) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, 0.31).isZero());
  EXPECT_EQ(s.lastVerdict(), SafetyVerdict::StaleState);
  EXPECT_TRUE(d.last().isZero());
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, -1.0).isZero());
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, std::numeric_limits<double>::quiet_NaN()).isZero());
  // Not latched: fresh state moves again (ramping from zero).
  t += 0.02;
  const Twist2 again = s.apply({0.3, 0.0, 0.0}, t, 0.0);
  EXPECT_GT(again.vx, 0.0);
  EXPECT_LT(again.vx, 0.3);
  EXPECT_FALSE(s.stopped());
}

TEST(SafetyLayer, StaleCommandGivesZeros) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t - 0.3, t, 0.0).isZero());
  EXPECT_EQ(s.lastVerdict(), SafetyVerdict::StaleCommand);
}

TEST(SafetyLayer, WatchdogZerosWhenTheLoopStopsCalling) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  EXPECT_FALSE(s.watchdog(t + 0.1));
  EXPECT_FALSE(d.last().isZero());
  EXPECT_TRUE(s.watchdog(t + 0.3));
  EXPECT_TRUE(d.last().isZero());
  // After the gap the next command ramps from zero, not from 0.3.
  const Twist2 next = s.apply({0.3, 0.0, 0.0}, t + 0.32, 0.0);
  EXPECT_LT(next.vx, 0.3);
}

TEST(SafetyLayer, NonFiniteCommandGivesZeros) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  const Twist2 out = s.apply({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, t, 0.0);
  EXPECT_TRUE(out.isZero());
  EXPECT_EQ(s.lastVerdict(), SafetyVerdict::NotFinite);
}

TEST(SafetyLayer, BumperZerosAndLatches) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  d.bumper_ = true;
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, 0.0).isZero());
  EXPECT_TRUE(s.stopped());
  EXPECT_EQ(s.stopReason(), "bumper");
  d.bumper_ = false;
  t += 0.02;
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, 0.0).isZero());  // latched
  s.clearStop();
  t += 0.02;
  EXPECT_GT(s.apply({0.3, 0.0, 0.0}, t, 0.0).vx, 0.0);
}

TEST(SafetyLayer, BumperWithoutLatchOnlyZerosWhilePressed) {
  cp::test::RecordingDriver d;
  SafetyParams p = params();
  p.bumper_latches = false;
  SafetyLayer s(d, p);
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  d.bumper_ = true;
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, 0.0).isZero());
  EXPECT_FALSE(s.stopped());
  d.bumper_ = false;
  t += 0.02;
  EXPECT_GT(s.apply({0.3, 0.0, 0.0}, t, 0.0).vx, 0.0);
}

TEST(SafetyLayer, OperatorStopLatchesAndKeepsTheFirstReason) {
  cp::test::RecordingDriver d;
  SafetyLayer s(d, params());
  double t = 0.0;
  settle(s, {0.3, 0.0, 0.0}, t);
  const int stops = d.stops();
  s.operatorStop("space bar");
  EXPECT_EQ(d.stops(), stops + 1);
  EXPECT_TRUE(d.last().isZero());
  s.stop("camera lost");
  EXPECT_TRUE(s.stopped());
  EXPECT_EQ(s.stopReason(), "operator: space bar");
  EXPECT_TRUE(s.apply({0.3, 0.0, 0.0}, t, 0.0).isZero());
  EXPECT_EQ(s.lastVerdict(), SafetyVerdict::Stopped);
}

TEST(SafetyLayer, DestructionZerosTheDriver) {
  cp::test::RecordingDriver d;
  {
    SafetyLayer s(d, params());
    double t = 0.0;
    settle(s, {0.3, 0.0, 0.0}, t);
    EXPECT_FALSE(d.last().isZero());
  }
  EXPECT_TRUE(d.last().isZero());
}

TEST(SafetyLayer, RejectsBadLimitsNamingThem) {
  cp::test::RecordingDriver d;
  SafetyParams p = params();
  p.max_linear_accel = 0.0;
  try {
    SafetyLayer s(d, p);
    FAIL();
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_linear_accel"), std::string::npos);
  }
}
