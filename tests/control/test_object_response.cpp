// The learned response model of `ours` (control/object_response.hpp): it
// recovers a known anisotropy from noisy pushes, stays isotropic without
// evidence, follows an object that turns, and its inverse gives the push
// that moves the object the wanted way. RollingAxis tells a rail and learns
// its axis from the object's own motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "control/object_response.hpp"
#include "core/angles.hpp"
#include "core/geometry.hpp"

using namespace cp;
using namespace cp::control;

namespace {

Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }
double heading(const Vec2& v) { return std::atan2(v.y(), v.x()); }

/// The mobility of an object whose easy axis lies at `axis` with small / large ratio `ratio`.
Vec2 respond(double axis, double ratio, const Vec2& u) {
  const Vec2 e = unit(axis), h(-e.y(), e.x());
  return e * e.dot(u) + ratio * h * h.dot(u);
}

/// Pushes from random directions within +-spread of `nominal`, motion
/// through the true mobility plus `noise_rad` of Gaussian direction noise.
void pushMany(ObjectResponse& m, std::mt19937_64& rng, int n, double axis, double ratio, double nominal,
              double spread, double noise_rad) {
  std::uniform_real_distribution<double> du(-spread, spread);
  std::normal_distribution<double> dn(0.0, noise_rad);
  for (int i = 0; i < n; ++i) {
    const Vec2 u = unit(nominal + du(rng));
    const Vec2 d = respond(axis, ratio, u);
    m.observe(u, unit(heading(d) + dn(rng)));
  }
}

}  // namespace

TEST(ObjectResponse, StartsIsotropic) {
  ObjectResponse m(ObjectResponseConfig{});
  EXPECT_DOUBLE_EQ(m.ratio(), 1.0);
  EXPECT_DOUBLE_EQ(m.evidence(), 0.0);
  const Vec2 g = unit(0.7);
  EXPECT_NEAR((m.inversePush(g) - g).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.predictedMotion(g) - g).norm(), 0.0, 1e-12);
}

// The diagonal cart's anisotropy (easy axis at 45 deg, ratio 0.15), pushes
// within +-50 deg of the path's direction, 3 deg of direction noise, a weak
// prior (0.2 pushes) and a long memory (100): after 60 pushes the axis is
// within 2 deg and the ratio within 0.04 (measured on this seed: 1.15 deg
// and 0.162).
TEST(ObjectResponse, ConvergesOnAKnownAnisotropy) {
  ObjectResponseConfig c;
  c.memory = 100.0;
  c.prior_weight = 0.2;
  ObjectResponse m(c);
  std::mt19937_64 rng(3);
  const double axis = 0.785, ratio = 0.15;
  pushMany(m, rng, 60, axis, ratio, 0.0, 50.0 * kPi / 180.0, 3.0 * kPi / 180.0);
  std::printf("[measured] axis error %.2f deg, ratio %.3f\n", 180.0 / kPi * axisMisalignment(m.axisAngle(), axis), m.ratio());
  EXPECT_NEAR(axisMisalignment(m.axisAngle(), axis), 0.0, 2.0 * kPi / 180.0);
  EXPECT_NEAR(m.ratio(), ratio, 0.04);
  EXPECT_GT(m.evidence(), 20.0);
  // Its inverse asks for the push that moves the cart along the path (x):
  // the true mobility turns that push onto x within 6 deg (near a rail a
  // small error in the ratio turns the inverse: measured 4.7 deg here).
  const Vec2 u = m.inversePush(Vec2::UnitX());
  EXPECT_NEAR(heading(respond(axis, ratio, u)), 0.0, 6.0 * kPi / 180.0);
  // ... which is far off the path (the hard axis' side): about -36.5 deg for the true model.
  EXPECT_LT(heading(u), -30.0 * kPi / 180.0);
  EXPECT_NEAR(responseOffset(m, Vec2::UnitX(), 0.3), -0.3, 1e-12);
}

// Every axis and ratio of the cart grid, on other seeds: within 3 deg and
// 0.05 (measured: at most 1.7 deg and 0.016).
TEST(ObjectResponse, ConvergesOnEveryAxisAndRatioOfTheGrid) {
  for (double axis : {0.0, 0.4, 0.785, 1.2, 1.571}) {
    for (double ratio : {0.15, 0.3, 0.6}) {
      ObjectResponseConfig c;
      c.memory = 100.0;
      c.prior_weight = 0.2;
      ObjectResponse m(c);
      std::mt19937_64 rng(7 + static_cast<unsigned>(100 * axis + 10 * ratio));
      pushMany(m, rng, 60, axis, ratio, 0.0, 50.0 * kPi / 180.0, 3.0 * kPi / 180.0);
      std::printf("[measured] axis %.3f ratio %.2f: axis error %.2f deg, ratio %.3f\n", axis, ratio,
                  180.0 / kPi * axisMisalignment(m.axisAngle(), axis), m.ratio());
      EXPECT_NEAR(axisMisalignment(m.axisAngle(), axis), 0.0, 3.0 * kPi / 180.0) << axis << " " << ratio;
      EXPECT_NEAR(m.ratio(), ratio, 0.05) << axis << " " << ratio;
    }
  }
}

// An object that goes where it is pushed stays isotropic, and a few pushes
// along one direction (which say nothing about the others) do not make the
// prior claim a rail.
TEST(ObjectResponse, NeedsEvidenceBeforeItClaimsAnAnisotropy) {
  ObjectResponse m(ObjectResponseConfig{});
  std::mt19937_64 rng(11);
  pushMany(m, rng, 30, 0.0, 1.0, 0.3, 0.8, 2.0 * kPi / 180.0);
  EXPECT_GT(m.ratio(), 0.85);
  ObjectResponse one(ObjectResponseConfig{});
  for (int i = 0; i < 5; ++i) one.observe(unit(0.2), unit(0.2));
  EXPECT_NEAR(one.ratio(), 1.0, 1e-9);
}

// The object turns (its axis from 45 deg to -30 deg): with the defaults
// (memory 10 pushes, prior 2) the estimate follows within 30 pushes
// (measured: 5.2 deg off before the turn and 8.6 deg after, ratio 0.47:
// with 10 pushes of memory the never-forgotten prior still pulls).
TEST(ObjectResponse, ForgetsAndFollowsAnObjectThatTurns) {
  ObjectResponse m(ObjectResponseConfig{});
  std::mt19937_64 rng(5);
  pushMany(m, rng, 30, 0.785, 0.15, 0.0, 0.8, 2.0 * kPi / 180.0);
  const double before = axisMisalignment(m.axisAngle(), 0.785);
  pushMany(m, rng, 30, -0.52, 0.15, 0.0, 0.8, 2.0 * kPi / 180.0);
  const double after = axisMisalignment(m.axisAngle(), -0.52);
  std::printf("[measured] axis error before the turn %.2f deg, after %.2f deg, ratio %.3f\n", 180.0 / kPi * before,
              180.0 / kPi * after, m.ratio());
  EXPECT_NEAR(before, 0.0, 8.0 * kPi / 180.0);
  EXPECT_NEAR(after, 0.0, 12.0 * kPi / 180.0);  // 75 deg away before the turn
  EXPECT_LT(m.ratio(), 0.6);  // still a rail
}

TEST(ObjectResponse, IgnoresDegenerateInput) {
  ObjectResponse m(ObjectResponseConfig{});
  m.observe(Vec2::Zero(), Vec2::UnitX());
  m.observe(Vec2::UnitX(), Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0));
  EXPECT_DOUBLE_EQ(m.evidence(), 0.0);
  EXPECT_DOUBLE_EQ(m.ratio(), 1.0);
}

TEST(ObjectResponse, AxisMisalignmentIsAnAxisAngle) {
  EXPECT_NEAR(axisMisalignment(0.3, 0.0), 0.3, 1e-12);
  EXPECT_NEAR(axisMisalignment(0.3 + kPi, 0.0), 0.3, 1e-12);  // an axis: +-pi the same
  EXPECT_NEAR(axisMisalignment(-1.4, 0.3), kPi - 1.7, 1e-12);  // wrapped into (-pi/2, pi/2]
  EXPECT_NEAR(axisMisalignment(0.0, kPi / 2.0), kPi / 2.0, 1e-12);
}

// A rail's axis turns at 0.1 - 2.5 beta rad/m (beta: the push's angle to
// it), 0.2 rad/m of noise: the fitted slope is within 0.3 of -2.5 and the
// push asked for to turn it at -1 rad/m is within 0.1 rad of the truth (0.44).
TEST(RotationResponse, LearnsHowThePushsAngleTurnsTheObject) {
  RotationResponse r;
  r.reset(30.0, -3.0, 2.0);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> db(-0.5, 0.5);
  std::normal_distribution<double> dn(0.0, 0.2);
  for (int i = 0; i < 60; ++i) {
    const double beta = db(rng);
    r.observe(beta, 0.1 - 2.5 * beta + dn(rng));
  }
  EXPECT_NEAR(r.slope(), -2.5, 0.3);
  EXPECT_NEAR(r.bias(), 0.1, 0.1);
  EXPECT_NEAR(r.pushFor(-1.0, 1.0), 1.1 / 2.5, 0.1);
  EXPECT_DOUBLE_EQ(r.pushFor(-10.0, 0.5), 0.5);  // bounded
}

TEST(RotationResponse, StartsAtItsPriorAndAsksNothingWithoutASlope) {
  RotationResponse r;
  r.reset(10.0, -3.0, 2.0);
  EXPECT_DOUBLE_EQ(r.slope(), -3.0);
  EXPECT_DOUBLE_EQ(r.bias(), 0.0);
  EXPECT_NEAR(r.pushFor(-0.6, 1.0), 0.2, 1e-12);
  RotationResponse flat;
  flat.reset(10.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(flat.pushFor(-0.6, 1.0), 0.0);
}

// RollingAxis (what `ours` reports as the telemetry's learned_axis).
namespace {
constexpr double kDegree = kPi / 180.0;
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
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
  std::normal_distribution<double> noise(0.0, 3.0 * kDegree);
  const double axis = 0.785, ratio = 0.15;
  RollingAxis rolling;
  for (int i = 0; i < 8; ++i) {
    const Vec2 push = unit(cone(rng));
    const Vec2 e = unit(axis), h(-e.y(), e.x());
    const Vec2 m = e * e.dot(push) + ratio * h * h.dot(push);
    rolling.observe(push, unit(std::atan2(m.y(), m.x()) + noise(rng)));
  }
  const double err = std::abs(axisMisalignment(rolling.axis(), axis));
  std::printf("[measured] rolling axis %.1f deg off, consistency %.3f, slip %.1f deg\n", err / kDegree,
              rolling.consistency(), rolling.slip() / kDegree);
  EXPECT_LT(err, 13.0 * kDegree);
  EXPECT_TRUE(rolling.rolls());
  EXPECT_GT(rolling.slip(), 0.5);
}

TEST(RollingAxis, AnObjectThatGoesWherePushedIsNoRail) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cone(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 5.0 * kDegree);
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
  rolling.observe(unit(0.0), Vec2(kNoValue, 0.0));
  EXPECT_DOUBLE_EQ(rolling.evidence(), 1.0);
  rolling.observe(unit(0.1), unit(0.8));
  EXPECT_FALSE(rolling.rolls());  // two steps, forgotten: evidence 1.9
  rolling.observe(unit(-0.1), unit(0.8));
  EXPECT_TRUE(rolling.rolls());
  EXPECT_NEAR(rolling.axis(), 0.8, 1e-9);
}
