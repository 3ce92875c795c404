// [ours] The room past the corridor's edge granted by its cause: a corridor
// so narrow that the robot, kept inside it, cannot steer even an object on
// the path (insidePushAngle below corridor_guard_min_angle), as the corridor
// a replan squeezes between a person and the furniture; elsewhere the robot
// stays inside (corridor_guard_room 0 in `ours`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "checkworld/box2d_push_world.hpp"
#include "control/controller_factory.hpp"
#include "control/target_point.hpp"

using namespace cp;
using namespace cp::control;

namespace {
constexpr double kRR = 0.23;
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TEST(InsidePushAngle, HowFarOffBehindTheRobotCanPushFromInside) {
  // w = 1.0 m, r_O 0.20: asin(0.27 / 0.43) = 38.9 deg.
  EXPECT_NEAR(insidePushAngle(0.5, kRR, 0.20), std::asin(0.27 / 0.43), 1e-12);
  EXPECT_NEAR(insidePushAngle(0.5, kRR, 0.20) / kDeg, 38.9, 0.1);
  // The largest random object (r_O 0.30) at w = 1.0 m: 30.6 deg.
  EXPECT_NEAR(insidePushAngle(0.5, kRR, 0.30) / kDeg, 30.6, 0.1);
  // The embedded scene's large box in the corridor replanned round a
  // person (w = 0.63 m): 11.5 deg.
  EXPECT_NEAR(insidePushAngle(0.315, kRR, 0.195) / kDeg, 11.5, 0.1);
  // Beside the object (w/2 >= 2 r_R + r_O): pi/2, at most.
  EXPECT_NEAR(insidePushAngle(0.7, kRR, 0.10), 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(insidePushAngle(2.0, kRR, 0.10), 0.5 * std::numbers::pi, 1e-12);
  // A corridor narrower than the robot's disc (w = 0.39 m): negative.
  EXPECT_LT(insidePushAngle(0.195, kRR, 0.195), 0.0);
  // Wider corridors never give less.
  double last = -10.0;
  for (double half = 0.1; half < 1.0; half += 0.01) {
    const double a = insidePushAngle(half, kRR, 0.2);
    EXPECT_GE(a, last) << half;
    last = a;
  }
}

TEST(GuardRoomShare, AllOfTheRoomOnlyWhereTheRobotCannotSteerFromInside) {
  const double min_angle = 0.35;  // rad, 20 deg
  // w = 1.0 m: every object up to r_O 0.30 can be steered from inside: the share.
  EXPECT_DOUBLE_EQ(guardRoomShare(0.5, kRR, 0.20, 0.0, min_angle), 0.0);
  EXPECT_DOUBLE_EQ(guardRoomShare(0.5, kRR, 0.30, 0.0, min_angle), 0.0);
  EXPECT_DOUBLE_EQ(guardRoomShare(0.5, kRR, 0.30, 0.4, min_angle), 0.4);
  // w = 0.63 m with the large box, and a corridor narrower than the robot: all of it.
  EXPECT_DOUBLE_EQ(guardRoomShare(0.315, kRR, 0.195, 0.0, min_angle), 1.0);
  EXPECT_DOUBLE_EQ(guardRoomShare(0.195, kRR, 0.195, 0.0, min_angle), 1.0);
  // Off (min_angle 0): the share alone, clamped to [0, 1].
  EXPECT_DOUBLE_EQ(guardRoomShare(0.315, kRR, 0.195, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(guardRoomShare(0.315, kRR, 0.195, 2.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(guardRoomShare(0.315, kRR, 0.195, -1.0, 0.0), 0.0);
  // The room itself then: 2 r_R + r_O - w/2 = 0.34 m in the replanned corridor.
  const double half = 0.315;
  EXPECT_NEAR(guardRoom(half, kRR, 0.195, guardRoomShare(half, kRR, 0.195, 0.0, min_angle)), 0.34, 1e-3);
}

TEST(GuardRoomShare, TheFitTestTakesTheRoomInANarrowCorridor) {
  // w = 0.63 m, r_O 0.195: the object 0.05 m off the path pushed to a
  // waypoint 0.5 m ahead puts the robot's disc past the edge: it fits only
  // with the room that corridor_guard_min_angle grants.
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 0.63, kRR, 0.195);
  const Vec2 o(1.0, 0.05), t(1.5, 0.0);
  EXPECT_FALSE(straightPushFits(c, o, t, 1.0, 0.0, 0.0, 0.0));
  EXPECT_TRUE(straightPushFits(c, o, t, 1.0, 0.0, 0.0, 0.35));
  // In the 1.0 m corridor the same min_angle keeps the share (0): the
  // pushing pose of an object 0.2 m off the path stays outside the fit.
  const Corridor w1(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.0, kRR, 0.20);
  EXPECT_FALSE(straightPushFits(w1, {1.0, 0.2}, {2.0, 0.0}, 1.0, 0.0, 0.0, 0.35));
}

// Closed loop in the check world: the `ours` preset (its defaults, nothing
// set) on the sine at w = 1.0 m, seed 42, keeps the robot inside where it
// cannot pass the object (insidePushAngle 30-39 deg there, above
// corridor_guard_min_angle). The preset before (corridor_guard_room 1)
// delivered the offset-mass box with the robot 0.041 m past the edge, and
// the disc and the drifting disc with it 0.015 and 0.046 m out (2 of 5
// inside). The narrow corridor's case (0.63 m) the check world does not
// show: a drifting 0.2 m box there is delivered with the robot kept inside
// as with the room (straight 23 s either way); it is the embedded scene's
// push past a standing person (pipeline_mover_tests, MoverPush.*).
namespace {
cp::checkworld::TrialResult runOurs(const std::vector<Vec2>& path, double width,
                                    const cp::checkworld::ObjectSpec& obj, const SkillParams& p) {
  auto ctrl = makeController("ours", p);
  cp::checkworld::TrialSpec spec;
  spec.path = path;
  spec.width = width;
  spec.object = obj;
  spec.seed = 42;
  return cp::checkworld::runTrial(*ctrl, spec);
}
}  // namespace

TEST(NarrowRoomClosedLoop, OursStaysInsideTheSineAtOneMetre) {
  int ok = 0, delivered = 0;
  for (const auto& obj : cp::checkworld::standardObjects()) {
    const auto r = runOurs(cp::checkworld::sinePath(), 1.0, obj, SkillParams{});
    std::printf("[measured] ours, sine w = 1.0, %-12s %s, robot %.3f m, object %.3f m past the edge, %.0f s\n",
                obj.name.c_str(), r.end_state.c_str(), r.max_robot_violation, r.max_object_violation, r.time);
    ok += r.delivered && !r.violated;
    delivered += r.delivered;
    // With the whole room past the edge (the preset before) the offset-mass
    // box was delivered with the robot 0.041 m outside.
    if (obj.name == "offset_mass") {
      EXPECT_LE(r.max_robot_violation, 0.0);
    }
  }
  EXPECT_EQ(delivered, 5);
  EXPECT_GE(ok, 4);
}

