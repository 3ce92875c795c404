// Driving a rail (control/rail_drive.hpp): the pure-pursuit turn onto the
// path, and the online model of the turn per metre against the push line's
// sideways shift that sets the shift for that turn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "control/rail_drive.hpp"
#include "core/angles.hpp"
#include "core/geometry.hpp"

using namespace cp;
using namespace cp::control;

TEST(PursuitTurn, TurnsTowardsThePointAhead) {
  // Straight at the point: no turn. The point 90 deg to the left, 1 m
  // away: the circle through it tangent to the heading, radius 0.5 m.
  EXPECT_NEAR(pursuitTurn(0.3, 2.0 * Vec2(std::cos(0.3), std::sin(0.3))), 0.0, 1e-12);
  EXPECT_NEAR(pursuitTurn(0.0, Vec2(0.0, 1.0)), 2.0, 1e-12);
  EXPECT_NEAR(pursuitTurn(0.0, Vec2(0.0, -1.0)), -2.0, 1e-12);
  // 30 deg to the right at 0.5 m: 2 sin(-30 deg) / 0.5 = -2 rad/m.
  EXPECT_NEAR(pursuitTurn(kPi / 2.0, 0.5 * Vec2(std::cos(kPi / 3.0), std::sin(kPi / 3.0))), -2.0, 1e-9);
  // Headed away from the point (west, the point east and a little north,
  // to the right of the heading): the turn is to the right, towards it.
  EXPECT_LT(pursuitTurn(kPi, Vec2(1.0, 0.1)), 0.0);
  EXPECT_EQ(pursuitTurn(1.0, Vec2::Zero()), 0.0);
}

TEST(TurnPerShift, StartsAtThePriorAndInvertsIt) {
  TurnPerShiftConfig c;
  c.prior_slope = -10.0;
  const TurnPerShift m(c);
  EXPECT_EQ(m.evidence(), 0.0);
  EXPECT_NEAR(m.bias(), 0.0, 1e-12);
  EXPECT_NEAR(m.slope(), -10.0, 1e-9);
  // -0.5 rad/m of turn: 5 cm to the left; more than the bound: the bound.
  EXPECT_NEAR(m.shiftFor(-0.5, 0.1), 0.05, 1e-9);
  EXPECT_NEAR(m.shiftFor(5.0, 0.08), -0.08, 1e-12);
  EXPECT_NEAR(m.shiftFor(-5.0, 0.08), 0.08, 1e-12);
}

// A rail whose turn per metre is 0.4 + slope x shift (a bias: it turns
// pushed along its axis; the slope of the other sign from the prior's in
// the second case), 0.1 rad/m of noise, shifts spread over +-6 cm as a
// drive would ask: both are learned from 30 steps (measured: slope -25
// learned -23.0, 15 learned 12.0 against the prior's -10: within 25 %),
// so the shift asked for a turn gives it within 0.2 rad/m.
TEST(TurnPerShift, LearnsTheSlopeAndItsSignAndTheBias) {
  for (const double slope : {-25.0, 15.0}) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> shift(-0.06, 0.06);
    std::normal_distribution<double> noise(0.0, 0.1);
    TurnPerShift m;  // prior slope -10
    for (int i = 0; i < 30; ++i) {
      const double e = shift(rng);
      m.observe(e, 0.4 + slope * e + noise(rng));
    }
    EXPECT_NEAR(m.slope(), slope, 0.25 * std::abs(slope)) << "slope " << slope;
    EXPECT_NEAR(m.bias(), 0.4, 0.1) << "slope " << slope;
    const double e = m.shiftFor(-0.5, 0.2);
    std::printf("[measured] slope %.1f: learned %.2f, bias %.3f, turn asked -0.5 got %.3f rad/m\n", slope,
                m.slope(), m.bias(), 0.4 + slope * e);
    EXPECT_NEAR(0.4 + slope * e, -0.5, 0.2) << "slope " << slope;
  }
}

TEST(TurnPerShift, ForgetsAnOldSlopeAndIgnoresNonFinite) {
  TurnPerShift m;
  for (int i = 0; i < 30; ++i) m.observe(i % 2 ? 0.05 : -0.05, -20.0 * (i % 2 ? 0.05 : -0.05));
  EXPECT_NEAR(m.slope(), -20.0, 3.0);
  m.observe(std::nan(""), 1.0);
  m.observe(0.05, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(m.slope(), -20.0, 3.0);
  // The rail now turns the other way (the contact moved to another face):
  // the memory of 10 steps follows it within 30.
  for (int i = 0; i < 30; ++i) m.observe(i % 2 ? 0.05 : -0.05, 20.0 * (i % 2 ? 0.05 : -0.05));
  EXPECT_GT(m.slope(), 10.0);
}

TEST(TurnPerShift, ANearZeroSlopeDoesNotAskForTheLargestShiftOnNoise) {
  TurnPerShiftConfig c;
  c.prior_slope = -10.0;
  c.prior_weight = 0.0;
  TurnPerShift m(c);
  for (int i = 0; i < 20; ++i) m.observe(i % 2 ? 0.05 : -0.05, 0.0);
  EXPECT_NEAR(m.slope(), 0.0, 1e-6);
  // Taken at a fifth of the prior's magnitude: 0.1 rad/m asks for 5 cm, not the bound.
  EXPECT_NEAR(std::abs(m.shiftFor(0.1, 0.3)), 0.05, 1e-6);
}
