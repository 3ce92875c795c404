// Target point selection (Eq. 1-2) on the paper's Fig. 2 setting and on
// degenerate paths, checked against an independent evaluation of Eq. 2 and
// against the naive full search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "control/target_point.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "unit_sine_path.hpp"

using namespace cp;
using namespace cp::control;

namespace {
constexpr double kRR = 0.23, kRO = 0.10;

Path sinePath() { return cp::control_test::unitSinePath(); }

/// Objects on the path (and slightly off it) at every 0.25 m of arc length.
std::vector<Vec2> objectsAlong(const Path& path, double offset) {
  std::vector<Vec2> out;
  for (double s = 0.0; s < path.length() - 0.3; s += 0.25) {
    const Vec2 t = path.tangentAt(s);
    out.push_back(path.pointAt(s) + offset * Vec2(-t.y(), t.x()));
  }
  return out;
}
}  // namespace

TEST(TargetPoint, Fig2ChosenTargetsSatisfyEq2AndLieAhead) {
  const Path path = sinePath();
  for (double w : {1.0, 1.4, 1.6, 1.8}) {
    const Corridor c(path, w, kRR, kRO);
    TargetPointSelector sel(c, {});
    int feasible = 0, n = 0;
    for (const Vec2& o : objectsAlong(path, 0.0)) {
      const TargetPoint tp = sel.select(o);
      ++n;
      EXPECT_GT(tp.lookahead, 0.0) << "w=" << w;
      EXPECT_GT(path.arcLength(tp.index), tp.s_object);
      if (!tp.feasible) continue;
      ++feasible;
      // Independent check of Eq. 2 with the definitions of the header.
      const Eq2Check e = checkEq2(c, o, tp.s_object, tp.index, {});
      EXPECT_TRUE(e.satisfied) << "w=" << w << " s=" << tp.s_object;
      EXPECT_GE(w / 2 - e.zeta * (e.d_max + 2 * kRR), -1e-12);
      EXPECT_GE(w / 2 - e.zeta * (e.d_min + kRR), -1e-12);
    }
    std::printf("w=%.1f: %d of %d targets satisfy Eq. 2\n", w, feasible, n);
    EXPECT_GT(feasible, n / 2) << "w=" << w;
  }
}

TEST(TargetPoint, LookaheadGrowsWithWidth) {
  // For zeta = 1 (w >= 4 (r_R + r_O) = 1.32). Below that, Eq. 2's bounds are
  // w / (2 zeta) = 2 (r_R + r_O) whatever w is: the lookahead no longer depends
  // on w except through zeta in J (smaller zeta, longer lookahead).
  const Path path = sinePath();
  double previous = 0.0;
  for (double w : {1.4, 1.6, 1.8, 2.0, 2.4}) {
    TargetPointSelector sel(Corridor(path, w, kRR, kRO), {});
    double sum = 0.0;
    int n = 0;
    for (const Vec2& o : objectsAlong(path, 0.0)) {
      sum += sel.select(o).lookahead;
      ++n;
    }
    const double mean = sum / n;
    std::printf("w=%.1f: mean lookahead %.3f m\n", w, mean);
    EXPECT_GT(mean, previous) << "w=" << w;
    previous = mean;
  }
}

TEST(TargetPoint, ZetaBelowOneAllowsAMildShortcut) {
  // w = 1.0 < 4 (r_R + r_O) = 1.32: zeta = 0.76 relaxes Eq. 2.
  const Path path = sinePath();
  const Corridor c(path, 1.0, kRR, kRO);
  ASSERT_LT(c.zeta(), 1.0);
  TargetPointConfig forced;
  forced.zeta_override = 1.0;
  TargetPointSelector with_zeta(c, {}), zeta_one(c, forced);
  double sum_zeta = 0.0, sum_one = 0.0;
  int feasible_zeta = 0, feasible_one = 0;
  for (const Vec2& o : objectsAlong(path, 0.0)) {
    const TargetPoint a = with_zeta.select(o), b = zeta_one.select(o);
    sum_zeta += a.lookahead;
    sum_one += b.lookahead;
    feasible_zeta += a.feasible;
    feasible_one += b.feasible;
    if (a.feasible) {
      EXPECT_GE(a.d_max, 0.0);
    }
  }
  std::printf("w=1.0: summed lookahead %.3f m with zeta=%.3f, %.3f m with zeta=1; feasible %d vs %d\n", sum_zeta,
              c.zeta(), sum_one, feasible_zeta, feasible_one);
  EXPECT_GT(sum_zeta, sum_one);
  EXPECT_GE(feasible_zeta, feasible_one);
}

TEST(TargetPoint, StraightPathTargetsTheFarthestWaypointInReach) {
  const Path path = Path({Vec2(0, 0), Vec2(3.0, 0)}).resampled(0.05);
  TargetPointSelector sel(Corridor(path, 1.4, kRR, kRO), {});
  const TargetPoint tp = sel.select(Vec2(0.5, 0.0));
  EXPECT_TRUE(tp.feasible);
  EXPECT_EQ(tp.index, path.size() - 1);
  EXPECT_NEAR(tp.d_max, 0.0, 1e-12);
}

TEST(TargetPoint, MatchesTheNaiveFullSearch) {
  std::mt19937 rng(7);
  std::normal_distribution<double> off(0.0, 0.15);
  const Path path = sinePath();
  for (double w : {1.0, 1.4, 1.8}) {
    const Corridor c(path, w, kRR, kRO);
    TargetPointConfig cfg;
    TargetPointSelector sel(c, cfg);
    int compared = 0;
    for (double s = 0.0; s < path.length(); s += 0.07) {
      const Vec2 o = path.pointAt(s) + Vec2(off(rng), off(rng));
      const TargetPoint a = sel.select(o);
      const TargetPoint b = selectTargetNaive(c, o, cfg);
      ASSERT_EQ(a.feasible, b.feasible) << "w=" << w << " s=" << s;
      EXPECT_EQ(a.index, b.index) << "w=" << w << " s=" << s;
      if (a.feasible) {
        EXPECT_NEAR(a.cost, b.cost, 1e-12);
      }
      ++compared;
    }
    EXPECT_GT(compared, 50);
  }
}

TEST(TargetPoint, NarrowingWidthProfileShortensTheLookahead) {
  const Path path = Path({Vec2(0, 0), Vec2(1.5, 0), Vec2(3.0, 1.5)}).resampled(0.05);
  std::vector<double> widths(path.size(), 1.8);
  const Corridor wide(path, widths, kRR, kRO);
  for (std::size_t i = path.size() / 3; i < path.size(); ++i) widths[i] = 1.4;
  const Corridor narrow(path, widths, kRR, kRO);
  TargetPointSelector a(wide, {}), b(narrow, {});
  const Vec2 o(0.4, 0.0);
  const TargetPoint ta = a.select(o), tb = b.select(o);
  std::printf("lookahead %.2f m in 1.8 m, %.2f m where it narrows to 1.4 m\n", ta.lookahead, tb.lookahead);
  EXPECT_GT(ta.lookahead, tb.lookahead);
  EXPECT_TRUE(checkEq2(narrow, o, tb.s_object, tb.index, {}).satisfied);
  EXPECT_FALSE(checkEq2(narrow, o, ta.s_object, ta.index, {}).satisfied);
}

TEST(TargetPoint, FallsBackToTheNearestWaypointAheadWhenNothingSatisfiesEq2) {
  // The object 0.5 m off the path of a 1.0 m corridor: every push line is far from the path.
  const Path path = Path({Vec2(0, 0), Vec2(3.0, 0)}).resampled(0.05);
  const Corridor c(path, 1.0, kRR, kRO);
  TargetPointSelector sel(c, {});
  const TargetPoint tp = sel.select(Vec2(1.0, 0.6));
  EXPECT_FALSE(tp.feasible);
  EXPECT_GT(path.arcLength(tp.index), tp.s_object);
  EXPECT_LT(tp.lookahead, 0.06);  // the first waypoint past the projection
}

TEST(TargetPoint, CappedMarginLeavesEq2ItsMinimumDMax) {
  const double zeta = inflexibility(1.0, kRR, 0.06);  // 0.862: a small object in a 1.0 m corridor
  // Off, or already met (1.4 m: zeta 1, the bound is 0.7 - 0.15 - 0.46 = 0.09): the margin as given.
  EXPECT_EQ(cappedMargin(0.15, 1.0, zeta, kRR, 0.0), 0.15);
  EXPECT_EQ(cappedMargin(0.15, 1.4, 1.0, kRR, 0.05), 0.15);
  // Capped: the d_max bound (w/2 - m) / zeta - 2 r_R is then exactly min_d_max (0.15 would make it -0.054).
  const double m = cappedMargin(0.15, 1.0, zeta, kRR, 0.05);
  EXPECT_LT(m, 0.15);
  EXPECT_NEAR((0.5 - m) / zeta - 2.0 * kRR, 0.05, 1e-12);
  // Never below 0, never above the margin asked for.
  EXPECT_EQ(cappedMargin(0.15, 0.8, 0.7, kRR, 0.2), 0.0);
  EXPECT_EQ(cappedMargin(0.0, 1.0, zeta, kRR, 0.05), 0.0);
}

TEST(TargetPoint, CappedMarginGivesASmallObjectInANarrowCorridorARealTarget) {
  // The sine of the protocol, 1.0 m wide, a 6 cm object on the path, target_margin 0.15 m.
  const Path path = sinePath();
  const Corridor c(path, 1.0, kRR, 0.06);
  TargetPointConfig full;
  full.margin = 0.15;
  TargetPointConfig capped = full;
  capped.min_d_max = 0.05;
  int n = 0, full_feasible = 0, capped_feasible = 0;
  double full_look = 0.0, capped_look = 0.0;
  for (const Vec2& o : objectsAlong(path, 0.0)) {
    if (path.project(o).s < 0.2) continue;  // at the start P lies behind the path's first waypoint (d_min)
    TargetPointSelector a(c, full), b(c, capped);
    const TargetPoint ta = a.select(o), tb = b.select(o);
    ++n;
    full_feasible += ta.feasible;
    capped_feasible += tb.feasible;
    full_look += ta.lookahead;
    capped_look += tb.lookahead;
    if (tb.feasible) {
      EXPECT_TRUE(checkEq2(c, o, tb.s_object, tb.index, capped).satisfied);
    }
  }
  std::printf("[measured] %d objects: feasible %d (full margin) / %d (capped), mean lookahead %.3f / %.3f m\n", n,
              full_feasible, capped_feasible, full_look / n, capped_look / n);
  // The full margin: nothing is feasible, the target is the waypoint a few centimetres ahead.
  EXPECT_EQ(full_feasible, 0);
  EXPECT_LT(full_look / n, 0.06);
  // Capped: every one gets a target that satisfies Eq. 2, decimetres ahead.
  EXPECT_EQ(capped_feasible, n);
  EXPECT_GT(capped_look / n, 0.3);
}

TEST(TargetPoint, DegeneratePaths) {
  // One waypoint: the target is that waypoint.
  {
    const Corridor c(Path({Vec2(1, 1)}), 1.4, kRR, kRO);
    TargetPointSelector sel(c, {});
    const TargetPoint tp = sel.select(Vec2(0, 0));
    EXPECT_EQ(tp.index, 0u);
    EXPECT_TRUE(tp.point.isApprox(Vec2(1, 1)));
  }
  // Two waypoints, and duplicates (dropped by Path).
  {
    const Corridor c(Path({Vec2(0, 0), Vec2(0, 0), Vec2(2, 0), Vec2(2, 0)}), 1.4, kRR, kRO);
    TargetPointSelector sel(c, {});
    const TargetPoint tp = sel.select(Vec2(0.3, 0.1));
    EXPECT_EQ(tp.index, 1u);
    EXPECT_TRUE(std::isfinite(tp.point.x()) && std::isfinite(tp.point.y()));
  }
  // Object past the last waypoint: the last waypoint (the goal).
  {
    const Path path = Path({Vec2(0, 0), Vec2(2, 0)}).resampled(0.1);
    TargetPointSelector sel(Corridor(path, 1.4, kRR, kRO), {});
    const TargetPoint tp = sel.select(Vec2(2.5, 0.2));
    EXPECT_EQ(tp.index, path.size() - 1);
    EXPECT_TRUE(tp.feasible);
  }
}

TEST(TargetPoint, TracksTheProjectionAfterAJump) {
  const Path path = sinePath();
  const Corridor c(path, 1.4, kRR, kRO);
  TargetPointSelector sel(c, {});
  sel.select(path.pointAt(0.5));
  const TargetPoint far = sel.select(path.pointAt(5.0));  // outside the tracking window
  EXPECT_NEAR(far.s_object, 5.0, 0.05);
}

// [ours] fit_fallback's test alone: a straight push fits when the robot's
// pose behind the object and the object's way stay inside the corridor.
TEST(StraightPushFits, AlongThePathFitsAcrossItFromOutsideDoesNot) {
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.4, kRR, kRO);
  // On the path, pushing along it: everything inside.
  EXPECT_TRUE(straightPushFits(c, {1.0, 0.0}, {2.0, 0.0}, 1.0, 0.0));
  // 0.3 m off the path, pushing straight back to the nearest waypoint ahead:
  // the pose behind lies 0.63 m out, the robot's disc 0.16 m past the edge.
  EXPECT_FALSE(straightPushFits(c, {1.0, 0.3}, {1.05, 0.0}, 1.0, 0.0));
  EXPECT_NEAR(straightPushExcess(c, {1.0, 0.3}, {1.05, 0.0}, 1.0, 0.0), 0.155, 0.005);
  // The same object pushed at a shallow angle to a far waypoint: fits.
  EXPECT_TRUE(straightPushFits(c, {1.0, 0.3}, {3.0, 0.0}, 1.0, 0.0));
  // A push whose way would carry the object's disc out of the corridor.
  EXPECT_FALSE(straightPushFits(c, {1.0, 0.3}, {3.0, 0.62}, 1.0, 0.0));
  // The reserve: a pose 1 cm inside the edge fits with 0, not with 2 cm.
  const double y = 0.7 - kRR - 0.01;  // robot pose's lateral offset
  EXPECT_TRUE(straightPushFits(c, {1.0 + kRR + kRO, y}, {3.0, y}, 1.0, 0.0));
  EXPECT_FALSE(straightPushFits(c, {1.0 + kRR + kRO, y}, {3.0, y}, 1.0, 0.02));
  // A target on the object: no push direction.
  EXPECT_FALSE(straightPushFits(c, {1.0, 0.0}, {1.0, 0.0}, 1.0, 0.0));
}

// [ours] fit_max_miss alone: with no fitting candidate, the least-missing one
// only when it misses by at most max_miss, else the nearest waypoint (i0).
TEST(StraightPushFits, NearestFittingTargetTakesANearMissOnlyUpToMaxMiss) {
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.4, kRR, kRO);
  const std::size_t i0 = c.path().indexAtOrAfter(1.05), i_end = c.path().indexAtOrAfter(1.3);
  // 0.3 m off the path: everything within 0.25 m ahead misses (pose outside).
  const Vec2 o(1.0, 0.3);
  double least = std::numeric_limits<double>::infinity();
  std::size_t least_j = i0;
  for (std::size_t j = i0; j <= i_end; ++j) {
    const double e = straightPushExcess(c, o, c.path()[j], 1.0, 0.0);
    ASSERT_GT(e, 0.0) << j;
    if (e < least) least = e, least_j = j;
  }
  ASSERT_NE(least_j, i0);
  EXPECT_EQ(nearestFittingTarget(c, o, 1.0, i0, i_end, 0.0, least + 1e-6), least_j);
  EXPECT_EQ(nearestFittingTarget(c, o, 1.0, i0, i_end, 0.0, least - 1e-6), i0);
  // A range with a fitting candidate: the nearest that fits, whatever max_miss.
  const std::size_t far_end = c.path().indexAtOrAfter(3.5);
  const std::size_t fit = nearestFittingTarget(c, o, 1.0, i0, far_end, 0.0, 0.0);
  EXPECT_TRUE(straightPushFits(c, o, c.path()[fit], 1.0, 0.0));
  EXPECT_FALSE(straightPushFits(c, o, c.path()[fit - 1], 1.0, 0.0));
  std::printf("[measured] least miss within 0.25 m ahead: %.3f m; nearest fitting %.2f m ahead\n", least,
              c.path().arcLength(fit) - 1.0);
}

// The selector's fallback with fit_fallback: an object 0.3 m off the path
// with a margin that makes Eq. 2 infeasible gets a target it can be pushed
// to from inside the corridor, not the waypoint beside it.
TEST(StraightPushFits, FallbackSkipsTheWaypointBesideTheObject) {
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.4, kRR, kRO);
  TargetPointConfig cfg;
  cfg.margin = 0.4;  // nothing satisfies Eq. 2
  const Vec2 o(1.0, 0.3);
  TargetPointSelector paper(c, cfg);
  const TargetPoint a = paper.select(o);
  ASSERT_FALSE(a.feasible);
  EXPECT_FALSE(straightPushFits(c, o, a.point, a.s_object, 0.0));
  cfg.fit_fallback_range = 10.0;
  TargetPointSelector ours(c, cfg);
  const TargetPoint b = ours.select(o);
  EXPECT_FALSE(b.feasible);
  EXPECT_TRUE(straightPushFits(c, o, b.point, b.s_object, 0.0));
  EXPECT_GT(b.lookahead, a.lookahead);
  // the nearest that fits: one waypoint nearer does not
  const TargetPoint nearer{c.path()[b.index - 1], b.index - 1};
  EXPECT_FALSE(straightPushFits(c, o, nearer.point, b.s_object, 0.0));
  std::printf("[measured] fallback: paper's %.2f m ahead, fit_fallback's %.2f m ahead\n", a.lookahead, b.lookahead);
}

// fit_anywhere (the controller's stall_fit_time): the same fitting fallback
// mid-path, where fit_fallback_range (here 0.5 m of a 4 m path) does not reach.
TEST(StraightPushFits, FitAnywhereAppliesTheFittingFallbackMidPath) {
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.4, kRR, kRO);
  TargetPointConfig cfg;
  cfg.margin = 0.4;  // nothing satisfies Eq. 2
  cfg.fit_fallback_range = 0.5;
  const Vec2 o(1.0, 0.3);
  TargetPointSelector selector(c, cfg);
  const TargetPoint plain = selector.select(o);
  ASSERT_FALSE(plain.feasible);
  EXPECT_FALSE(straightPushFits(c, o, plain.point, plain.s_object, 0.0));
  const TargetPoint fit = selector.select(o, true);
  EXPECT_FALSE(fit.feasible);
  EXPECT_TRUE(straightPushFits(c, o, fit.point, fit.s_object, 0.0));
  EXPECT_GT(fit.lookahead, plain.lookahead);
}
