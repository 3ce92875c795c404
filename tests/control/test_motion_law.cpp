// The motion law of Sec. V (Eq. 3-7) and Fig. 5's directions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "control/adaptation.hpp"
#include "control/motion_law.hpp"
#include "core/angles.hpp"

using namespace cp;
using namespace cp::control;

TEST(MotionLaw, AlphaIsAngleTORAtTheObject) {
  const Vec2 o(0, 0), t(1, 0);
  EXPECT_NEAR(std::abs(robotAngle(Vec2(-1, 0), o, t)), kPi, 1e-12);  // behind
  EXPECT_NEAR(robotAngle(Vec2(0.5, 0), o, t), 0.0, 1e-12);            // between O and T
  EXPECT_NEAR(robotAngle(Vec2(0, 1), o, t), kPi / 2, 1e-12);          // left: CCW positive
  EXPECT_NEAR(robotAngle(Vec2(0, -1), o, t), -kPi / 2, 1e-12);
  // Rotation invariant: the object frame's x axis is O->T.
  EXPECT_NEAR(robotAngle(Vec2(0, -1), o, Vec2(0, 1)), kPi, 1e-12);
}

TEST(MotionLaw, PushDirectionFig5) {
  // Behind the object: straight at the target.
  EXPECT_TRUE(pushDirection(kPi).isApprox(Vec2(1, 0), 1e-12));
  // Behind and to the left: towards the object's centre (along R->O).
  for (double a : {2.5, 2.8, -2.5, -2.9}) {
    const Vec2 r(std::cos(a), std::sin(a));  // robot position in the object frame
    const Vec2 v = pushDirection(a);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_GT(v.dot(-r), 0.999) << a;  // points at O
  }
  // In front: away from the object.
  for (double a : {0.3, -0.6, 1.2}) EXPECT_GT(pushDirection(a).dot(Vec2(std::cos(a), std::sin(a))), 0.999);
}

TEST(MotionLaw, RelocationGoesAroundTheObjectNeverThroughIt) {
  for (double a = -kPi + 0.01; a < kPi; a += 0.01) {
    const Vec2 r(std::cos(a), std::sin(a));  // unit offset from O to R
    const Vec2 v = relocateDirection(a);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_LE(v.dot(-r), 1e-12) << "alpha=" << a;  // never towards the centre
    // A small step along it turns the robot towards alpha = pi (behind).
    const double to_back = std::abs(angleDiff(kPi, a));
    const Vec2 moved = r + std::min(0.01, 0.5 * to_back) * v;
    const double after = std::atan2(moved.y(), moved.x());
    EXPECT_LT(std::abs(angleDiff(kPi, after)), to_back) << "alpha=" << a;
    // ... and keeps it outside the object: the distance to O does not shrink.
    EXPECT_GE(moved.norm(), 1.0);
  }
}

TEST(MotionLaw, BlendAtAlphaPiIsPurePushing) {
  const double psi = pushActivation(kPi, kPi, kPi / 3);
  EXPECT_DOUBLE_EQ(psi, 1.0);
  const Vec2 v = psi * pushDirection(kPi) + (1 - psi) * relocateDirection(kPi);
  EXPECT_TRUE(v.normalized().isApprox(Vec2(1, 0), 1e-12));
  // Symmetric and wrapped: -pi + d is as close to pi as pi - d.
  EXPECT_NEAR(pushActivation(-kPi + 0.3, kPi, 1.0), pushActivation(kPi - 0.3, kPi, 1.0), 1e-12);
  EXPECT_LT(pushActivation(kPi / 2, kPi, kPi / 3), 0.4);
}

TEST(MotionLaw, MotionErrorIsSignedCCW) {
  const Vec2 o(0, 0), t(2, 0);
  EXPECT_NEAR(motionError(o, t, Vec2(1, 0.1)), std::atan2(0.1, 1), 1e-12);  // drifted left: +
  EXPECT_NEAR(motionError(o, t, Vec2(1, -0.1)), -std::atan2(0.1, 1), 1e-12);
  EXPECT_NEAR(motionError(o, t, Vec2(0.5, 0)), 0.0, 1e-12);
}

TEST(MotionLaw, CompensationMovesTheRobotToTheSideThatCorrectsTheDrift) {
  // The object drifts left (gamma > 0) more than expected: the robot must
  // move left (+y in the object frame) so it pushes more to the right.
  const Vec2 v = compensateDirection(0.3, 0.0);
  EXPECT_GT(v.y(), 0.0);
  EXPECT_NEAR(v.norm(), 0.3, 1e-12);
  EXPECT_TRUE(compensateDirection(0.2, 0.2).isZero(1e-15));  // as expected: nothing to correct
  EXPECT_LT(compensateDirection(-0.3, 0.0).y(), 0.0);
}

TEST(MotionLaw, Eq7SlowsDownForDeviatingObjects) {
  EXPECT_DOUBLE_EQ(modulatedSpeed(0.15, 0.0), 0.15);
  EXPECT_DOUBLE_EQ(modulatedSpeed(0.15, -1.0), 0.075);
  EXPECT_LT(modulatedSpeed(0.15, 0.5), modulatedSpeed(0.15, 0.2));
}

TEST(MotionLaw, GoalSlowdownScalesLinearlyDownToItsFloor) {
  EXPECT_DOUBLE_EQ(goalSlowdownSpeed(0.15, 1.0, 0.0, 0.06), 0.15);   // off
  EXPECT_DOUBLE_EQ(goalSlowdownSpeed(0.15, 1.0, 0.3, 0.06), 0.15);   // far from the goal
  EXPECT_DOUBLE_EQ(goalSlowdownSpeed(0.15, 0.2, 0.3, 0.0), 0.10);    // linear inside
  EXPECT_DOUBLE_EQ(goalSlowdownSpeed(0.15, 0.05, 0.3, 0.06), 0.06);  // held at the floor
  EXPECT_DOUBLE_EQ(goalSlowdownSpeed(0.15, 0.0, 0.3, 0.0), 0.0);     // no floor: stops at the goal
  EXPECT_DOUBLE_EQ(goalSlowdownSpeed(0.04, 0.05, 0.3, 0.06), 0.04);  // the floor never raises a slower V
}

// [ours] push_steer_gain's law alone, against the two kinds of object it
// tells apart: one that follows the push, one that keeps its own direction.
TEST(MotionLaw, SteerOffsetBringsAFollowerBackAndTurnsTheRailAcrossItsAxis) {
  EXPECT_DOUBLE_EQ(steerOffset(0.2, 0.5, 0.0, 1.0), 0.2);           // gain 0: off
  EXPECT_DOUBLE_EQ(steerOffset(0.2, std::nan(""), 0.5, 1.0), 0.2);          // no measurement
  EXPECT_NEAR(steerOffset(0.0, 0.4, 0.5, 1.0), -0.2, 1e-12);        // drifted left: push to the right
  EXPECT_DOUBLE_EQ(steerOffset(0.0, 3.0, 1.0, 0.35), -0.35);        // bounded
  EXPECT_NEAR(steerOffset(0.0, 2.0 * kPi + 0.1, 1.0, 1.0), -0.1, 1e-12);  // the error is wrapped
  // An object that moves along the push line (motion error = offset): the
  // offset decays geometrically to 0 (factor 1 - gain per measurement).
  double follower = 0.3;
  for (int i = 0; i < 20; ++i) follower = steerOffset(follower, follower, 0.3, 0.35);
  EXPECT_LT(std::abs(follower), 0.3 * std::pow(0.7, 19));
  // A rail (it moves 0.3 rad to the left whatever the push, until pushed
  // more than 0.5 rad across its axis, then it follows the push): the offset
  // grows until the push is 0.5 rad across, then the rail follows and the
  // offset returns towards O->T.
  double rail = 0.0, worst = 0.0;
  bool turned = false;
  for (int i = 0; i < 40; ++i) {
    turned = turned || 0.3 - rail > 0.5;
    const double motion = turned ? rail : 0.3;
    rail = steerOffset(rail, motion, 0.3, 0.35);
    worst = std::min(worst, rail);
  }
  EXPECT_LT(worst, -0.2);  // it did push across
  EXPECT_TRUE(turned);
  EXPECT_LT(std::abs(rail), 0.01);  // and came back onto the line
  std::printf("[measured] follower offset after 20 steps %.2g rad; rail: most across %.2f rad\n", follower, worst);
}

// [ours] push_align_gain's term alone: nothing behind the object, a slide
// round it towards alpha = pi growing with the angle off the line, at most 1.
TEST(MotionLaw, AlignCorrectionSlidesTheRobotBackOntoThePushLine) {
  EXPECT_TRUE(alignCorrection(kPi, 2.0).isZero());
  EXPECT_TRUE(alignCorrection(kPi - 0.2, 0.0).isZero());
  EXPECT_TRUE(alignCorrection(std::nan(""), 2.0).isZero());
  for (double a : {kPi - 0.2, -kPi + 0.2, 2.5, -2.6}) {
    const Vec2 v = alignCorrection(a, 2.0);
    EXPECT_NEAR(v.norm(), std::min(1.0, 2.0 * std::abs(angleDiff(a, kPi))), 1e-12) << a;
    // A small step along it (the robot on the unit circle about O) brings alpha nearer pi.
    const Vec2 r(std::cos(a), std::sin(a));
    const Vec2 moved = r + 0.01 * v;
    const double a2 = std::atan2(moved.y(), moved.x());
    EXPECT_LT(std::abs(angleDiff(a2, kPi)), std::abs(angleDiff(a, kPi))) << a;
  }
  EXPECT_NEAR(alignCorrection(kPi / 2, 2.0).norm(), 1.0, 1e-12);  // bounded
}

TEST(MotionLaw, PushSlipTellsARailFromAnObjectThatFollowsThePush) {
  // Pushed from 0.3 rad off the line O->T (alpha = pi + 0.3), an object that
  // follows the push moves 0.3 rad off O->T: no slip.
  EXPECT_NEAR(pushSlip(0.3, angleDiff(kPi + 0.3, kPi)), 0.0, 1e-12);
  // A rail at 0.6 rad to O->T moves along it whatever the push's angle.
  for (double push : {-0.3, 0.0, 0.2}) EXPECT_NEAR(pushSlip(0.6, push), 0.6 - push, 1e-12) << push;
  // Wrapped: motion and push on either side of +-pi.
  EXPECT_NEAR(pushSlip(3.1, -3.1), 3.1 + 3.1 - 2.0 * kPi, 1e-12);
}

TEST(MotionLaw, PushYawRateTurnsAgainstTheMotionErrorWithinItsWindow) {
  const double facing = 0.7;  // what the heading loop would command
  // An object drifting to the left of O->T (gamma > 0): turn clockwise, so
  // the bumper's front drags it back to the right; and the other way round.
  EXPECT_NEAR(pushYawRate(0.2, 0.0, facing, 1.0, 0.5, kPi), -0.2, 1e-12);
  EXPECT_NEAR(pushYawRate(-0.3, 0.0, facing, 2.0, 1.0, kPi), 0.6, 1e-12);
  // Bounded by max_rate.
  EXPECT_NEAR(pushYawRate(2.0, 0.0, facing, 1.0, 0.5, kPi), -0.5, 1e-12);
  // Off (gain 0) or no measurement yet: the heading loop's rate.
  EXPECT_EQ(pushYawRate(0.2, 0.0, facing, 0.0, 0.5, kPi), facing);
  EXPECT_EQ(pushYawRate(std::nan(""), 0.0, facing, 1.0, 0.5, kPi), facing);
  // At the window's edge (the object 0.4 rad to the left of the heading), a
  // clockwise turn would take the object farther out of view: the heading
  // loop takes over; a counter-clockwise one brings it back and is kept.
  EXPECT_EQ(pushYawRate(0.2, 0.4, facing, 1.0, 0.5, 0.4), facing);
  EXPECT_NEAR(pushYawRate(-0.2, 0.4, facing, 1.0, 0.5, 0.4), 0.2, 1e-12);
  EXPECT_NEAR(pushYawRate(0.2, 0.39, facing, 1.0, 0.5, 0.4), -0.2, 1e-12);  // inside: free
  EXPECT_EQ(pushYawRate(-0.2, -0.4, -facing, 1.0, 0.5, 0.4), -facing);     // mirrored
}

TEST(MotionLaw, AlignGainSwitchesWhereTheRobotCannotPassTheObject) {
  // 2 r_R + r_O against w/2: 0.56 fits in 1.4 m, not in 1.0 m.
  EXPECT_EQ(alignGain(1.4, 0.23, 0.10, 2.0, 0.5), 2.0);
  EXPECT_EQ(alignGain(1.0, 0.23, 0.10, 2.0, 0.5), 0.5);
  EXPECT_EQ(alignGain(1.0, 0.23, 0.04, 2.0, 0.5), 2.0);  // exactly beside: fits
  EXPECT_EQ(alignGain(1.0, 0.23, 0.0401, 2.0, 0.5), 0.5);
  EXPECT_EQ(alignGain(1.0, 0.23, 0.10, 2.0, 0.0), 0.0);  // off where it does not fit, as before
}

TEST(MotionLaw, RotateAboutKeepsTheDistance) {
  const Vec2 o(1, 1), t(2, 1);
  EXPECT_TRUE(rotateAbout(t, o, kPi / 2).isApprox(Vec2(1, 2), 1e-12));
  EXPECT_TRUE(rotateAbout(t, o, 0.0).isApprox(t, 1e-12));
  EXPECT_NEAR((rotateAbout(t, o, -0.3) - o).norm(), 1.0, 1e-12);
  EXPECT_NEAR(robotAngle(Vec2(0, 1), o, rotateAbout(t, o, 0.2)), kPi - 0.2, 1e-12);
}

TEST(MotionLaw, DipoleFieldLeadsBehindTheObject) {
  EXPECT_TRUE(dipoleDirection(kPi).isApprox(Vec2(1, 0), 1e-12));
  // Beside the object the field points backwards (orbiting to the back).
  EXPECT_LT(dipoleDirection(kPi / 2).x(), -0.99);
  // In front it leads away, never into the object.
  EXPECT_GT(dipoleDirection(0.1).dot(Vec2(std::cos(0.1), std::sin(0.1))), 0.0);
}

TEST(MotionLaw, ObjectFrameToWorld) {
  EXPECT_TRUE(objectToWorld(Vec2(1, 0), Vec2(1, 1), Vec2(1, 3)).isApprox(Vec2(0, 1), 1e-12));
  EXPECT_TRUE(objectToWorld(Vec2(0, 1), Vec2(1, 1), Vec2(1, 3)).isApprox(Vec2(-1, 0), 1e-12));
}
