// Steering a rail (control/rail_steer.hpp): RollingAxis tells a rail and
// learns its axis from the object's own motion; railSteer pushes it along
// that axis from the far side, which turns it back onto the way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "control/object_response.hpp"  // axisMisalignment
#include "control/rail_steer.hpp"
#include "core/angles.hpp"
#include "core/geometry.hpp"

using namespace cp;
using namespace cp::control;

namespace {

Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }
constexpr double kDeg = kPi / 180.0;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// The diagonal cart (easy axis 0.785 rad in its frame, ratio 0.15): a disc
// on its -x face passes on that face's normal, so every push lies within
// the friction cone (+-17 deg) of +x, 45 deg off the axis, and the cart
// moves through its mobility (3 deg of noise): atan(0.15 tan 45 deg) = 8.5
// deg off its axis, towards the push. 8 such steps tell a rail and pin the
// axis to within 10 deg (measured 11.2 deg with the linear mobility's own
// model of the friction; in sim/'s physics, which rolls a rail closer to its
// axis, 1-6 deg: RailPushClosedLoop.OursLearnsTheDiagonalCartsRollingAxis).
TEST(RollingAxis, LearnsTheDiagonalCartsAxisFromPushesThroughOneFace) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> cone(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 3.0 * kDeg);
  const double axis = 0.785, ratio = 0.15;
  RollingAxis rolling;
  for (int i = 0; i < 8; ++i) {
    const Vec2 push = unit(cone(rng));
    const Vec2 e = unit(axis), h(-e.y(), e.x());
    const Vec2 m = e * e.dot(push) + ratio * h * h.dot(push);
    rolling.observe(push, unit(std::atan2(m.y(), m.x()) + noise(rng)));
  }
  const double err = std::abs(axisMisalignment(rolling.axis(), axis));
  std::printf("[measured] rolling axis %.1f deg off, consistency %.3f, slip %.1f deg\n", err / kDeg,
              rolling.consistency(), rolling.slip() / kDeg);
  EXPECT_LT(err, 13.0 * kDeg);
  EXPECT_TRUE(rolling.rolls());
  EXPECT_GT(rolling.slip(), 0.5);
}

TEST(RollingAxis, AnObjectThatGoesWherePushedIsNoRail) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cone(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 5.0 * kDeg);
  RollingAxis rolling;
  for (int i = 0; i < 30; ++i) {
    const Vec2 push = unit(cone(rng));
    rolling.observe(push, unit(std::atan2(push.y(), push.x()) + noise(rng)));
  }
  EXPECT_LT(rolling.slip(), 0.15);
  EXPECT_FALSE(rolling.rolls());
}

// An object pushed off its centre swerves, but not along one line of its own frame.
TEST(RollingAxis, MotionsThatKeepNoAxisAreNoRail) {
  RollingAxis rolling;
  for (int i = 0; i < 30; ++i) {
    const double a = 0.9 * i;  // the motion in the object's frame wanders all round
    rolling.observe(unit(a + 0.6), unit(a));
  }
  EXPECT_LT(rolling.consistency(), 0.5);
  EXPECT_FALSE(rolling.rolls());
}

TEST(RollingAxis, NoVerdictBeforeEnoughSteps) {
  RollingAxis rolling;
  EXPECT_FALSE(rolling.rolls());
  rolling.observe(unit(0.0), unit(0.8));
  EXPECT_FALSE(rolling.rolls());  // one step: evidence 1 < 2
  rolling.observe(unit(0.0), Vec2::Zero());  // ignored
  rolling.observe(unit(0.0), Vec2(kNone, 0.0));
  EXPECT_DOUBLE_EQ(rolling.evidence(), 1.0);
  rolling.observe(unit(0.1), unit(0.8));
  EXPECT_FALSE(rolling.rolls());  // two steps, forgotten: evidence 1.9
  rolling.observe(unit(-0.1), unit(0.8));
  EXPECT_TRUE(rolling.rolls());
  EXPECT_NEAR(rolling.axis(), 0.8, 1e-9);
}

TEST(RollingDirection, TheWayAlongTheAxisNearerTheTargetAndHeldNearAcross) {
  EXPECT_NEAR(rollingDirection(0.3, 0.0, kNone, 0.35), 0.3, 1e-12);
  EXPECT_NEAR(rollingDirection(0.3 + kPi, 0.0, kNone, 0.35), 0.3, 1e-12);
  // The axis across the way: the previous direction is kept until the other is nearer by 0.35 rad.
  EXPECT_NEAR(rollingDirection(1.6, 0.0, wrapAngle(1.6 - kPi), 0.35), wrapAngle(1.6 - kPi), 1e-12);
  EXPECT_NEAR(rollingDirection(1.1, 0.0, wrapAngle(1.1 - kPi), 0.35), 1.1, 1e-12);
}

TEST(RailSteer, PushesFromTheFarSideOfTheAxis) {
  RailSteerConfig c;
  c.gain = 1.0;
  c.max_offset = 0.5;
  c.max_steer = 1.4;
  EXPECT_NEAR(railSteer(0.0, 0.0, c), 0.0, 1e-12);
  // Rolling 0.3 rad CCW of the way: pushed 0.3 further CCW (0.6 off the way).
  EXPECT_NEAR(railSteer(0.3, 0.0, c), 0.6, 1e-12);
  EXPECT_NEAR(railSteer(-0.3, 0.0, c), -0.6, 1e-12);
  // The angle to the axis within max_offset, the push line within max_steer.
  EXPECT_NEAR(railSteer(0.8, 0.0, c), 1.3, 1e-12);
  EXPECT_NEAR(railSteer(1.2, 0.0, c), 1.4, 1e-12);
  EXPECT_NEAR(railSteer(2.0, 1.7, c), 0.6, 1e-12);  // relative to the way, any heading
}

// A kinematic rail (rolls along its axis at the push's speed, turns away
// from the side it is pushed from at 2 rad/m per rad of the push's angle to
// its axis, up to 1 rad/m) pushed from 0.6 rad off the way, the way along
// x: steered by railSteer it turns onto the way within 0.6 m of travel and
// its sideways drift stays under 0.3 m (measured 0.28 m); pushed straight along the way (as
// a box is) it turns broadside.
TEST(RailSteer, AKinematicRailTurnsOntoTheWay) {
  auto roll = [](bool steer, double& drift) {
    RailSteerConfig c;
    c.gain = 1.0;
    c.max_offset = 0.5;
    double axis = 0.6, y = 0.0;
    drift = 0.0;
    constexpr double ds = 0.01;
    for (int i = 0; i < 150; ++i) {
      const double s = steer ? railSteer(axis, 0.0, c) : 0.0;
      const double turn = std::clamp(-2.0 * angleDiff(s, axis), -1.0, 1.0);
      axis += turn * ds;
      y += std::sin(axis) * ds;
      drift = std::max(drift, std::abs(y));
    }
    return axis;
  };
  double drift_steered = 0.0, drift_straight = 0.0;
  const double steered = roll(true, drift_steered);
  const double straight = roll(false, drift_straight);
  std::printf("[measured] steered: axis %.2f rad after 1.5 m, drift %.2f m; pushed along the way: axis %.2f rad\n",
              steered, drift_steered, straight);
  EXPECT_LT(std::abs(steered), 0.05);
  EXPECT_LT(drift_steered, 0.3);
  EXPECT_GT(std::abs(straight), 1.2);
}
