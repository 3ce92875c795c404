// Turning a rail onto the way before driving it (control/rail_steer.hpp,
// railAlign; the skill's rail_align_turn): beyond turn_above off the way it
// is pushed across its axis at one end, else driven along its axis from the
// far side of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/rail_steer.hpp"
#include "core/angles.hpp"

using namespace cp;
using namespace cp::control;

namespace {
constexpr double kDeg = kPi / 180.0;
}  // namespace

TEST(RailAlign, DrivesAlongTheAxisFromItsFarSideWhenNearlyAlong) {
  RailAlignConfig c;  // turn above 0.35 rad, gain 0.5, at most 0.3 rad
  // The axis 0.2 rad CCW of the way: driven, the push 0.1 rad further CCW.
  const RailAlignPush a = railAlign(0.2, 0.0, false, c);
  EXPECT_FALSE(a.turning);
  EXPECT_NEAR(a.push, 0.3, 1e-12);
  // CW of the way: the push further CW; the bound holds.
  c.gain = 5.0;
  EXPECT_NEAR(railAlign(-0.3, 0.0, false, c).push, -0.6, 1e-12);
  // Along the way: pushed along it.
  EXPECT_NEAR(railAlign(1.0, 1.0, false, c).push, 1.0, 1e-12);
}

TEST(RailAlign, TurnsAcrossTheAxisWhenFarOffUntilWithinTheRelease) {
  RailAlignConfig c;
  c.turn_above = 0.35;
  c.turn_release = 0.15;
  // 0.6 rad CCW of the way: turned clockwise, the front end pushed to the
  // axis' right, the rear to its left.
  const RailAlignPush a = railAlign(0.6, 0.0, false, c);
  ASSERT_TRUE(a.turning);
  EXPECT_EQ(a.turn, -1.0);
  EXPECT_NEAR(a.push_front, 0.6 - kPi / 2.0, 1e-12);
  EXPECT_NEAR(a.push_rear, 0.6 + kPi / 2.0, 1e-12);
  EXPECT_NEAR(a.push, a.push_front, 1e-12);
  // Either push has a part along the way (the front's) or against it (the rear's), never across both.
  EXPECT_GT(std::cos(a.push_front), 0.0);
  // CW of the way: turned counter-clockwise.
  EXPECT_EQ(railAlign(-0.6, 0.0, false, c).turn, 1.0);
  // Hysteresis: 0.25 rad off goes on turning once turning, is driven otherwise.
  EXPECT_TRUE(railAlign(0.25, 0.0, true, c).turning);
  EXPECT_FALSE(railAlign(0.25, 0.0, false, c).turning);
  EXPECT_FALSE(railAlign(0.1, 0.0, true, c).turning);
}

// A kinematic rail (the sign of sim/'s box cart, control/README.md): pushed
// delta off its axis at its rear it turns away from the push at 4 rad/m per
// rad (at most 1.5 rad/m); pushed across its axis at an end it swings that
// end round the other at 3 rad per metre the end moves. It starts 0.8 rad
// off the way on the path; 2 m of pushing, 1 cm steps. Pushed along the way
// (the push at the target, no turn) the axis goes broadside; aligned, it
// ends along the way and near the path.
TEST(RailAlign, AKinematicRailIsTurnedThenDrivenOntoTheWay) {
  auto run = [](bool align, double& drift, double& travelled) {
    RailAlignConfig c;
    double axis = 0.8, x = 0.0, y = 0.0;
    bool turning = false;
    drift = 0.0;
    constexpr double ds = 0.01;
    for (int i = 0; i < 200; ++i) {
      // The way: the path (y = 0, along +x) 0.5 m ahead.
      const double wanted = std::atan2(-y, 0.5);
      const double dir = std::abs(angleDiff(axis, wanted)) <= kPi / 2.0 ? axis : wrapAngle(axis + kPi);
      if (align) {
        const RailAlignPush a = railAlign(dir, wanted, turning, c);
        turning = a.turning;
        if (turning) {
          // The front end pushed across: the axis turns by a.turn x 3 rad/m,
          // the centre moves half the end's way across the axis.
          axis += a.turn * 3.0 * ds;
          x += 0.5 * std::cos(a.push_front) * ds;
          y += 0.5 * std::sin(a.push_front) * ds;
          drift = std::max(drift, std::abs(y));
          continue;
        }
        axis += std::clamp(-4.0 * angleDiff(a.push, dir), -1.5, 1.5) * ds;
      } else {
        axis += std::clamp(-4.0 * angleDiff(wanted, dir), -1.5, 1.5) * ds;
      }
      const double d = std::abs(angleDiff(axis, dir)) <= kPi / 2.0 ? axis : wrapAngle(axis + kPi);
      x += std::cos(d) * ds;
      y += std::sin(d) * ds;
      drift = std::max(drift, std::abs(y));
    }
    travelled = x;
    const double along = std::abs(angleDiff(axis, 0.0));
    return std::min(along, kPi - along);
  };
  double drift_aligned = 0.0, drift_pushed = 0.0, x_aligned = 0.0, x_pushed = 0.0;
  const double aligned = run(true, drift_aligned, x_aligned);
  const double pushed = run(false, drift_pushed, x_pushed);
  std::printf("[measured] aligned: axis %.1f deg off the way after 2 m, drift %.2f m, %.2f m along; "
              "pushed along the way: axis %.1f deg off, drift %.2f m\n",
              aligned / kDeg, drift_aligned, x_aligned, pushed / kDeg, drift_pushed);
  EXPECT_LT(aligned, 5.0 * kDeg);
  EXPECT_LT(drift_aligned, 0.3);
  EXPECT_GT(x_aligned, 1.2);
  EXPECT_GT(pushed, 60.0 * kDeg);
  EXPECT_GT(drift_pushed, 0.15);
}
