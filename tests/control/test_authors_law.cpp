// Each departure of the authors' implementation (control/authors_law.hpp,
// authors_target.hpp) tested alone; then the `authors` controller in the
// check world (checkworld/box2d_push_world.hpp) with fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "checkworld/box2d_push_world.hpp"
#include "control/authors_controller.hpp"
#include "control/authors_law.hpp"
#include "control/authors_target.hpp"
#include "control/controller_factory.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"

using namespace cp;
using namespace cp::control;

TEST(AuthorsLaw, AlphaIsInZeroToTwoPiWithPiBehind) {
  const Vec2 o(0, 0), t(1, 0);
  EXPECT_NEAR(authorsAlpha({-1, 0}, o, t), kPi, 1e-12);
  EXPECT_NEAR(authorsAlpha({0, 1}, o, t), kPi / 2, 1e-12);
  EXPECT_NEAR(authorsAlpha({0, -1}, o, t), 1.5 * kPi, 1e-12);  // not -pi/2
  EXPECT_NEAR(authorsAlpha({-1, -1e-6}, o, t), kPi, 1e-5);    // no jump across pi
}

TEST(AuthorsLaw, GammaIsAbsoluteOrSignedAndNotWrapped) {
  const Vec2 o(0, 0), t(1, 0);
  EXPECT_NEAR(authorsGamma(o, t, {1, 0.1}, true), std::atan2(0.1, 1), 1e-12);
  EXPECT_NEAR(authorsGamma(o, t, {1, 0.1}, false), -std::atan2(0.1, 1), 1e-12);
  // Expected direction ~pi, executed ~-pi: the code does not wrap the difference.
  EXPECT_NEAR(authorsGamma(o, {-1, 1e-3}, {-1, -1e-3}, true), 2 * kPi - 2e-3, 1e-6);
}

TEST(AuthorsLaw, ImprovementIsAnyDropOfAbsoluteGammaOrADropOfMoreThanTenMilliradiansSigned) {
  EXPECT_TRUE(authorsImproved(0.10, 0.1001, true));
  EXPECT_FALSE(authorsImproved(0.10, 0.10, true));
  EXPECT_FALSE(authorsImproved(0.10, 0.105, false));
  EXPECT_TRUE(authorsImproved(0.10, 0.111, false));
}

TEST(AuthorsLaw, SigmaIsARunningVarianceWithAPriorOfOneHundredSamples) {
  AuthorsAlphaStats s;
  s.reset(kPi, kPi / 3, 100.0, true, false);
  EXPECT_NEAR(s.width(), kPi / 3, 1e-12);  // the prior is used as the width directly
  for (int i = 0; i < 100; ++i) s.observe(kPi);
  // Welford with 100 prior samples of "variance" pi/3 and 100 exact ones: half of it.
  EXPECT_NEAR(s.width(), kPi / 6, 1e-3);
  EXPECT_NEAR(s.mu(), kPi, 1e-12);
  EXPECT_NEAR(s.count(), 200.0, 1e-12);
  // As a standard deviation the same data give sqrt of the variance.
  AuthorsAlphaStats d;
  d.reset(kPi, kPi / 3, 100.0, false, false);
  for (int i = 0; i < 100; ++i) d.observe(kPi);
  EXPECT_NEAR(d.width(), std::sqrt((kPi / 3) * (kPi / 3) / 2), 1e-3);
}

TEST(AuthorsLaw, ResetRuleRestoresTheWidthBelowPiOverSixAndTheMeanOutsideTheBack) {
  AuthorsAlphaStats s, plain;
  s.reset(kPi, kPi / 3, 100.0, true, true);
  plain.reset(kPi, kPi / 3, 100.0, true, false);
  for (int i = 0; i < 150; ++i) {
    s.observe(kPi);
    plain.observe(kPi);
    EXPECT_GE(s.width(), kPi / 6);
  }
  EXPECT_NEAR(plain.width(), kPi / 3 * 100.0 / 250.0, 1e-9);  // without the rule it keeps shrinking
  EXPECT_GT(s.width(), kPi / 4);                                // with it: back to pi/3 after 100 samples
  AuthorsAlphaStats m;
  m.reset(kPi, kPi / 3, 1.0, true, true);
  m.observe(-2.0);  // mean (pi - 2) / 2 < pi/2: back to pi
  EXPECT_NEAR(m.mu(), kPi, 1e-12);
}

TEST(AuthorsLaw, PushActivationIsZeroBeyondTheGateAndOneWhileFar) {
  const double w = kPi / 3;
  const AuthorsActivation in = authorsActivation(kPi + 0.5, kPi, w, 0.35, 0.46, 0.6);
  EXPECT_NEAR(in.push, std::exp(-0.25 / (2 * w * w)), 1e-12);
  EXPECT_NEAR(in.relocate, 1.0 - in.push, 1e-12);
  const AuthorsActivation out = authorsActivation(kPi + 0.7, kPi, w, 0.35, 0.46, 0.6);
  EXPECT_EQ(out.push, 0.0);
  EXPECT_GT(out.relocate, 0.0);
  EXPECT_TRUE(out.compensate);
  const AuthorsActivation far = authorsActivation(kPi + 1.5, kPi, w, 0.50, 0.46, 0.6);
  EXPECT_EQ(far.push, 1.0);
  EXPECT_EQ(far.relocate, 0.0);
  EXPECT_FALSE(far.compensate);
  EXPECT_TRUE(far.approaching);
}

TEST(AuthorsLaw, CompensationIsWeightedByPsiPushAndCapped) {
  const Vec2 v = authorsCompensation(0.2, 0.1, 0.5, 0.5, 0.6);
  EXPECT_NEAR(v.x(), -0.5 * (0.1 - 0.2) * std::sin(0.2), 1e-12);
  EXPECT_NEAR(v.y(), -0.5 * (0.1 - 0.2) * std::cos(0.2), 1e-12);
  EXPECT_EQ(authorsCompensation(1.5, 0.1, 1.0, 0.5, 0.6).norm(), 0.0);  // norm 1.4 > cap
  EXPECT_EQ(authorsCompensation(0.2, 0.1, 0.5, 0.0, 0.6).norm(), 0.0);  // psi_relocate 0
  EXPECT_EQ(authorsCompensation(0.2, 0.1, 0.5, 0.5, 0.0).norm(), 0.0);  // cap 0 = off
}

TEST(AuthorsLaw, SpeedHasAFloorUnderEq7) {
  EXPECT_NEAR(authorsSpeed(0.15, 0.0, 0.08), 0.15, 1e-12);
  EXPECT_NEAR(authorsSpeed(0.15, 0.5, 0.08), 0.10, 1e-12);
  EXPECT_NEAR(authorsSpeed(0.15, 2.0, 0.08), 0.08, 1e-12);
  EXPECT_NEAR(authorsSpeed(0.05, 2.0, 0.08), 0.05, 1e-12);  // never above V_max
}

TEST(AuthorsLaw, HeadingLoopPausesTranslationOnlyForAPositiveErrorAboveThreshold) {
  AuthorsHeading h;
  auto c = h.step(0.2, 0.05, 0.6, 0.4, 0.6, 0.3);
  EXPECT_NEAR(c.wz, 0.12, 1e-12);  // no derivative on the first tick
  EXPECT_FALSE(c.pause);
  c = h.step(0.35, 0.05, 0.6, 0.4, 0.6, 0.3);
  EXPECT_NEAR(c.wz, 0.6, 1e-12);  // 0.21 + 0.4 * 3 clamped
  EXPECT_TRUE(c.pause);
  c = h.step(-0.35, 0.05, 0.6, 0.4, 0.6, 0.3);
  EXPECT_FALSE(c.pause);  // as coded: a negative error never pauses
}

namespace {
Corridor straightCorridor(double w, double r_o) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 60; ++i) pts.emplace_back(0.05 * i, 0.0);
  return Corridor(Path(pts), w, 0.23, r_o);
}
}  // namespace

TEST(AuthorsTarget, NearTheStartWithOnlyNearCandidatesTheTargetIsTheFixedLookahead) {
  // Far beside the path nothing satisfies Eq. 2 (d_min): the nearest waypoint
  // would be chosen, but near the start the fixed lookahead replaces it.
  AuthorsTargetSelector s;
  s.reset(straightCorridor(0.9, 0.1), 0.3, true);
  const AuthorsTarget t = s.select({0.02, 0.5});
  EXPECT_EQ(t.nearest, 0u);
  EXPECT_FALSE(t.feasible);
  EXPECT_NEAR(t.point.x(), 0.30, 1e-9);
}

TEST(AuthorsTarget, OnAStraightPathTheFarthestWaypointWinsAndNearTheGoalTheGoal) {
  AuthorsTargetSelector s;
  s.reset(straightCorridor(1.6, 0.1), 0.3, true);
  const AuthorsTarget start = s.select({0.02, 0.0});
  EXPECT_EQ(start.index, 60u);  // Eq. 2 holds all the way: no lookahead bound
  const AuthorsTarget t = s.select({1.0, 0.0});
  EXPECT_TRUE(t.feasible);
  EXPECT_EQ(t.index, 60u);
  const AuthorsTarget g = s.select({2.85, 0.01});
  EXPECT_NEAR(g.point.x(), 3.0, 1e-9);
}

TEST(AuthorsTarget, NothingFeasibleGivesTheNearestWaypointEvenBehindTheObject) {
  AuthorsTargetSelector s;
  s.reset(straightCorridor(0.9, 0.1), 0.3, true);
  s.select({1.01, 0.5});
  const AuthorsTarget t = s.select({1.01, 0.5});
  EXPECT_FALSE(t.feasible);
  EXPECT_EQ(t.index, 20u);  // x = 1.0, behind the object at x = 1.01
}

TEST(AuthorsTarget, TheCurrentTargetIsKeptWhenTheBestIsTheNextWaypoint) {
  // A coarse L: from (2, 0) only the corner (3, 0) satisfies Eq. 2 (w = 1.6).
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}};
  const Corridor c{Path(pts), 1.6, 0.23, 0.1};
  AuthorsTargetSelector hold, no_hold;
  hold.reset(c, 0.3, true);
  no_hold.reset(c, 0.3, false);
  const AuthorsTarget first = hold.select({2.5, 0.6});
  no_hold.select({2.5, 0.6});
  EXPECT_EQ(first.index, 6u);
  const AuthorsTarget h = hold.select({2.0, 0.0});
  const AuthorsTarget n = no_hold.select({2.0, 0.0});
  EXPECT_EQ(n.index, 3u);  // the waypoint right after the nearest (2)
  EXPECT_FALSE(n.held);
  EXPECT_TRUE(h.held);
  EXPECT_EQ(h.index, 6u);
}

TEST(AuthorsTarget, TwiceTheRobotRadiusInTheCurveConditionCutsTheCornerLess) {
  // A half circle of radius 1 m in 5 cm waypoints, w = 1.4 m, r_O = 0.1
  // (zeta = 1), the object on the path: the cost 1/d + d_max is lowest for
  // a chord whose sagitta is ~0.29 m, which the code's k = 1 allows (d_max
  // <= 0.47 m) and the paper's k = 2 does not (d_max <= 0.24 m): the deep
  // cut after which the robot relocates outside the corridor
  // (bench/eval/README.md, why authors falls short of Table I).
  std::vector<Vec2> pts;
  for (int i = 0; i <= 62; ++i) pts.emplace_back(std::sin(0.05 * i), 1.0 - std::cos(0.05 * i));
  const Corridor c{Path(pts), 1.4, 0.23, 0.1};
  const Vec2 o = pts[10];
  auto cut = [&](const AuthorsTarget& t) {
    double d = 0.0;
    const Vec2 u = (t.point - o).normalized();
    for (std::size_t j = t.nearest; j < t.index; ++j) {
      const Vec2 q = c.path()[j] - o;
      d = std::max(d, std::abs(u.x() * q.y() - u.y() * q.x()));
    }
    return d;
  };
  AuthorsTargetSelector code, paper;
  code.reset(c, 0.3, false, 1.0);
  paper.reset(c, 0.3, false, 2.0);
  code.select(o);
  paper.select(o);
  const AuthorsTarget tc = code.select(o), tp = paper.select(o);
  ASSERT_TRUE(tc.feasible && tp.feasible);
  EXPECT_GT(tc.index, tp.index);
  EXPECT_LE(cut(tc), 0.7 - 0.23 + 1e-9);
  EXPECT_GT(cut(tc), 0.7 - 2 * 0.23);  // the code's choice is one the paper's condition refuses
  EXPECT_LE(cut(tp), 0.7 - 2 * 0.23 + 1e-9);
  std::printf("[measured] arc of radius 1 m, w = 1.4: target index %zu (cut %.3f m) with k = 1, %zu (cut %.3f m) with k = 2\n",
              tc.index, cut(tc), tp.index, cut(tp));
}

TEST(AuthorsTarget, TheCurveRobotTermIsOneOrTwoRobotRadii) {
  SkillParams p;
  EXPECT_DOUBLE_EQ(p.authors_curve_robot_term, 1.0);  // the code's default
  p.authors_curve_robot_term = 2.5;
  EXPECT_THROW(makeController("authors", p), cp::InputError);
  p.authors_curve_robot_term = 2.0;
  EXPECT_NO_THROW(makeController("authors", p));
}

TEST(AuthorsController, IsBuiltByTheFactoryAndStopsOnBadInput) {
  auto c = makeController("authors", SkillParams{});
  EXPECT_EQ(c->name(), "authors");
  c->reset(straightCorridor(1.6, 0.1), {3.0, 0.0});
  SkillInput in;
  in.t = 0.0;
  in.robot = Pose2{-0.4, 0.0, 0.0};
  in.object = Vec2(0.0, 0.0);
  const SkillOutput far = c->step(in);
  EXPECT_EQ(far.state, PushState::Push);  // 0.4 m < 0.46 m: the blend acts
  EXPECT_GT(far.cmd.vx, 0.0);            // straight at the object from behind
  in.t = 0.05;
  in.object = Vec2(kNaN, 0.0);
  const SkillOutput bad = c->step(in);
  EXPECT_EQ(bad.cmd.vx, 0.0);
  EXPECT_EQ(bad.cmd.vy, 0.0);
}

TEST(AuthorsController, DeliversInTheCheckWorld) {
  // Five objects of the check world along the straight path, w = 1.8 m, seed 42.
  auto ctrl = makeController("authors", SkillParams{});
  int delivered = 0;
  for (const auto& obj : checkworld::standardObjects()) {
    checkworld::TrialSpec spec;
    spec.path = checkworld::straightPath();
    spec.width = 1.8;
    spec.object = obj;
    spec.seed = 42;
    const auto r = checkworld::runTrial(*ctrl, spec);
    std::printf("authors w=1.8 %-12s %s (%s) t=%.0fs err=%.3f violated %d\n", obj.name.c_str(), r.end_state.c_str(),
                r.reason.c_str(), r.time, r.final_error, r.violated ? 1 : 0);
    delivered += r.delivered;
  }
  EXPECT_GE(delivered, 3);
}
