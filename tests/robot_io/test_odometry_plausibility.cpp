// The odometry plausibility rules, each alone (jump, seq, frozen), and the
// checker that counts their violations to a fault: a one-off glitch warns, a
// lasting fault stops; what is implausible and the values are named.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "robot_io/odometry_plausibility.hpp"

using namespace cp::robot_io;

namespace {

Odometry at(double stamp, double x, double y = 0.0, double phi = 0.0, long seq = 0) {
  Odometry o;
  o.stamp = stamp;
  o.x = x;
  o.y = y;
  o.phi = phi;
  o.seq = seq;
  return o;
}

/// The test scene's robot: 0.15 m/s, 1.5 rad/s.
PlausibilityParams slowRobot() {
  SafetyParams s;
  s.max_speed = 0.15;
  return plausibilityFor(s);
}

bool has(const std::optional<std::string>& s, const std::string& part) {
  return s && s->find(part) != std::string::npos;
}

}  // namespace

TEST(OdometryJump, TenMetresInOnePollIsAJumpNamingTheDistanceAndTheSpeed) {
  const auto v = checkJump(at(1.00, 1.0), at(1.05, 11.0), slowRobot());
  ASSERT_TRUE(v);
  EXPECT_TRUE(has(v, "jumped 10.000 m in 0.050 s")) << *v;
  EXPECT_TRUE(has(v, "200.0 m/s implied")) << *v;
}

TEST(OdometryJump, DrivingAtTheSpeedLimitIsNoJumpEvenWithJitteredStamps) {
  const PlausibilityParams p = slowRobot();
  // 0.15 m/s for a 0.05 s poll period.
  EXPECT_FALSE(checkJump(at(1.00, 1.0), at(1.05, 1.0075), p));
  // A reply delayed by 0.35 s then a prompt one: 0.4 s of driving between
  // stamps 0.05 s apart (0.06 m) is still plausible.
  EXPECT_FALSE(checkJump(at(1.00, 1.0), at(1.05, 1.06), p));
  // The bound: 2 x 0.15 m/s over 0.05 + 0.5 s, + 0.05 m = 0.215 m.
  EXPECT_FALSE(checkJump(at(1.00, 0.0), at(1.05, 0.21), p));
  EXPECT_TRUE(checkJump(at(1.00, 0.0), at(1.05, 0.22), p));
}

TEST(OdometryJump, ATurnFasterThanTheYawLimitIsAJumpAcrossTheWrap) {
  const PlausibilityParams p = slowRobot();  // 2 x 1.5 rad/s over 0.55 s + 0.1 rad = 1.75 rad
  EXPECT_FALSE(checkJump(at(1.0, 0.0, 0.0, 3.1), at(1.05, 0.0, 0.0, -3.1), p));  // 0.08 rad across +-pi
  const auto v = checkJump(at(1.0, 0.0, 0.0, 0.0), at(1.05, 0.0, 0.0, 2.0), p);
  ASSERT_TRUE(v);
  EXPECT_TRUE(has(v, "turned 2.000 rad")) << *v;
}

TEST(OdometryJump, NoLaterStampNoVerdict) {
  EXPECT_FALSE(checkJump(at(1.0, 0.0), at(1.0, 50.0), slowRobot()));
}

TEST(OdometrySeq, BackwardsIsAViolationEqualIsNot) {
  EXPECT_FALSE(checkSeq(at(0, 0, 0, 0, 10), at(0, 0, 0, 0, 11)));
  EXPECT_FALSE(checkSeq(at(0, 0, 0, 0, 10), at(0, 0, 0, 0, 10)));
  const auto v = checkSeq(at(0, 0, 0, 0, 1250), at(0, 0, 0, 0, 1200));
  ASSERT_TRUE(v);
  EXPECT_TRUE(has(v, "seq went backwards: 1200 after 1250")) << *v;
}

TEST(OdometryFrozen, FrozenOnlyWhenUnchangedAndCommandedForFrozenTime) {
  const PlausibilityParams p = slowRobot();  // frozen_time 1 s
  const Odometry pose = at(0.0, 1.5, 2.0);
  EXPECT_FALSE(checkFrozen(30.0, 0.5, pose, p));  // still, but only just asked to move
  EXPECT_FALSE(checkFrozen(0.5, 30.0, pose, p));  // asked, and it moved 0.5 s ago
  const auto v = checkFrozen(30.0, 1.2, pose, p);
  ASSERT_TRUE(v);
  EXPECT_TRUE(has(v, "frozen at (1.500, 2.000")) << *v;
  EXPECT_TRUE(has(v, "for 30.00 s")) << *v;
}

TEST(OdometryFrozen, MotionAndStillnessThresholds) {
  const PlausibilityParams p = slowRobot();
  EXPECT_TRUE(asksForMotion({0.05, 0.0, 0.0}, p));
  EXPECT_TRUE(asksForMotion({0.0, 0.0, -0.2}, p));
  EXPECT_FALSE(asksForMotion({0.03, 0.03, 0.1}, p));
  EXPECT_TRUE(isStill(at(0, 1.0), at(1, 1.0005), p));
  EXPECT_FALSE(isStill(at(0, 1.0), at(1, 1.002), p));
  EXPECT_FALSE(isStill(at(0, 1.0, 0.0, 0.0), at(1, 1.0, 0.0, 0.01), p));
}

TEST(OdometryPlausibilityParams, BadValuesAreRefusedNamingThem) {
  PlausibilityParams p;
  p.frozen_time = std::nan("");
  try {
    OdometryPlausibility c(p);
    FAIL();
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frozen_time"), std::string::npos) << e.what();
  }
  p = PlausibilityParams{};
  p.max_violations = 0;
  EXPECT_THROW(OdometryPlausibility{p}, cp::InputError);
}

TEST(OdometryChecker, AOneOffGlitchWarnsButDoesNotFault) {
  OdometryPlausibility c(slowRobot());
  double t = 0.0;
  for (int i = 0; i < 20; ++i, t += 0.05) c.addSample(at(t, 0.1 * t, 0, 0, i));
  EXPECT_TRUE(c.addSample(at(t, 10.0, 0, 0, 20)));  // one wild reading
  t += 0.05;
  for (int i = 21; i < 60; ++i, t += 0.05) EXPECT_FALSE(c.addSample(at(t, 0.1 * t, 0, 0, i))) << i;
  EXPECT_EQ(c.violations(), 1);
  EXPECT_FALSE(c.fault());
}

TEST(OdometryChecker, ALastingJumpFaultsAtTheThirdSample) {
  OdometryPlausibility c(slowRobot());
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.05) c.addSample(at(t, 1.0, 1.0, 0, i));
  // The odometry now reads 10 m further on, and stays there (reset, relocated).
  for (int i = 10; i < 12; ++i, t += 0.05) {
    c.addSample(at(t, 11.0, 1.0, 0, i));
    EXPECT_FALSE(c.fault()) << i;
  }
  c.addSample(at(t, 11.0, 1.0, 0, 12));
  ASSERT_TRUE(c.fault());
  EXPECT_TRUE(has(c.fault(), "jumped 10.000 m")) << *c.fault();
  EXPECT_TRUE(has(c.fault(), "3 implausible readings within 1.0 s")) << *c.fault();
}

TEST(OdometryChecker, ATeleportingOdometryFaultsToo) {
  OdometryPlausibility c(slowRobot());
  double t = 0.0;
  int i = 0;
  for (; i < 10 && !c.fault(); ++i, t += 0.05) c.addSample(at(t, i % 2 ? 11.0 : 1.0, 0, 0, i));
  ASSERT_TRUE(c.fault());
  EXPECT_LE(i, 7);  // samples 1, 3, 5 jump
}

TEST(OdometryChecker, SeqRunningBackwardsFaults) {
  OdometryPlausibility c(slowRobot());
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.05) c.addSample(at(t, 1.0 + 0.005 * i, 0, 0, 100 + i));
  for (int i = 0; i < 3; ++i, t += 0.05) c.addSample(at(t, 1.05 + 0.005 * i, 0, 0, 90 - i));
  ASSERT_TRUE(c.fault());
  EXPECT_TRUE(has(c.fault(), "seq went backwards: 88 after 109")) << *c.fault();
}

TEST(OdometryChecker, RereadSamplesAreNotNewSamples) {
  OdometryPlausibility c(slowRobot());
  c.addSample(at(1.0, 1.0, 0, 0, 5));
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(c.addSample(at(1.0, 1.0, 0, 0, 5)));  // the same sample, read each tick
  EXPECT_FALSE(c.addSample(at(0.9, 50.0, 0, 0, 1)));  // older than the newest seen: ignored
  EXPECT_EQ(c.violations(), 0);
}

TEST(OdometryChecker, FrozenWhileCommandedFaultsButNotWhileHeld) {
  const PlausibilityParams p = slowRobot();
  OdometryPlausibility c(p);
  const cp::Twist2 push{0.15, 0.0, 0.0}, hold{};
  double t = 0.0;
  // Held still for 5 s: the odometry does not move, and need not.
  for (int i = 0; i < 100; ++i, t += 0.05) {
    c.addSample(at(t, 1.0, 1.0, 0.0, i));
    EXPECT_FALSE(c.tick(hold, t));
  }
  // Commanded, and the odometry moves: fine.
  for (int i = 100; i < 140; ++i, t += 0.05) {
    c.addSample(at(t, 1.0 + 0.15 * (t - 5.0), 1.0, 0.0, i));
    EXPECT_FALSE(c.tick(push, t));
  }
  // Commanded, and it freezes (the same values, the same seq): a violation
  // per tick from frozen_time on, the fault at the third.
  const double frozen_at = t;
  const Odometry last = at(t, 1.0 + 0.15 * (t - 5.0), 1.0, 0.0, 140);
  double fault_at = -1.0;
  for (int i = 0; i < 100 && fault_at < 0; ++i, t += 0.05) {
    Odometry o = last;
    o.stamp = t;
    c.addSample(o);
    c.tick(push, t);
    if (c.fault()) fault_at = t;
  }
  ASSERT_GT(fault_at, 0.0);
  EXPECT_GE(fault_at - frozen_at, p.frozen_time);
  EXPECT_LE(fault_at - frozen_at, p.frozen_time + 0.2);
  EXPECT_TRUE(has(c.fault(), "odometry frozen at")) << *c.fault();
}

TEST(OdometryChecker, FrozenCountsTheCommandedTimeEvenWhenStaleTicksInterleave) {
  // Every other tick's command is a safety zero (stale state under load):
  // the motion commands still add up, 1 s of them after 2 s.
  OdometryPlausibility c(slowRobot());
  c.addSample(at(0.0, 1.0));
  double t = 0.0;
  for (int i = 0; t < 5.0 && !c.fault(); ++i, t += 0.05) {
    c.addSample(at(t, 1.0, 0, 0, i));
    c.tick(i % 2 ? cp::Twist2{} : cp::Twist2{0.1, 0.0, 0.0}, t);
  }
  ASSERT_TRUE(c.fault());
  EXPECT_GE(t, 2.0);
  EXPECT_LT(t, 2.5);
}

TEST(OdometryChecker, ALongGapBetweenTicksCountsOnlyTheCommandHold) {
  // The loop stalls for 3 s with a motion command in force: the driver
  // zeroed the robot after its TTL, so the odometry rightly stood still.
  const PlausibilityParams p = slowRobot();
  OdometryPlausibility c(p);
  c.addSample(at(0.0, 1.0));
  c.tick({0.1, 0.0, 0.0}, 0.0);
  EXPECT_FALSE(c.tick({0.1, 0.0, 0.0}, 3.0));  // 0.25 s counted, not 3
  EXPECT_FALSE(c.fault());
  EXPECT_EQ(c.violations(), 0);
}

TEST(OdometryChecker, NoSampleAtAllWhileCommandedIsFrozenToo) {
  OdometryPlausibility c(slowRobot());
  c.addSample(at(0.0, 1.0));
  double t = 0.0;
  for (; t < 3.0 && !c.fault(); t += 0.05) c.tick({0.1, 0.0, 0.0}, t);
  ASSERT_TRUE(c.fault());
  EXPECT_LT(t, 1.5);
}
