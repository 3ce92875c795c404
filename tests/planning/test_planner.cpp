#include <gtest/gtest.h>

#include <chrono>

#include "core/errors.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/planner.hpp"
#include "test_maps.hpp"

using cp::Vec2;
using namespace cp::planning;

namespace {

constexpr double kRadius = 0.12;

PlannerParams fastParams() {
  PlannerParams p;
  p.time_limit = 0.5;
  p.seed = 7;
  return p;
}

/// Every waypoint and every segment between waypoints keeps the object disc
/// clear of obstacles (checked every 1/10 cell, independently of the planner).
void expectCollisionFree(const ClearanceField& f, const PlanResult& r, double radius) {
  ASSERT_GE(r.path.size(), 2u);
  ASSERT_EQ(r.clearance.size(), r.path.size());
  double worst = 1e9;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    worst = std::min(worst, f.clearance(r.path[i]));
    if (i == 0) continue;
    const Vec2 a = r.path[i - 1], b = r.path[i];
    const int steps = std::max(1, static_cast<int>((b - a).norm() / (0.1 * f.grid().resolution)));
    for (int k = 0; k <= steps; ++k) worst = std::min(worst, f.clearance(a + (b - a) * (double(k) / steps)));
  }
  EXPECT_GE(worst, radius) << "the object disc touches an obstacle";
}

/// Corridor width within a cell of `expected`, length within 10 % of the
/// reference shortest path (computed here, not by the planner).
void expectKnownAnswer(const cp::OccupancyGrid& g, const Vec2& start, const Vec2& goal, double expected_width,
                       const char* what) {
  Planner planner(g, fastParams());
  const PlanResult r = planner.plan(start, goal, kRadius);
  expectCollisionFree(planner.clearanceField(), r, kRadius);
  const cp::Corridor c = buildCorridor(r, 0.23, kRadius);
  const double ref = test_maps::referenceLength(planner.clearanceField(), start, goal, kRadius + 0.01);
  ASSERT_GT(ref, 0.0);
  std::printf("[%s] width %.3f m (expected %.3f), length %.3f m (reference %.3f, ratio %.3f), source %s\n", what,
              c.width(), expected_width, r.path.length(), ref, r.path.length() / ref, r.source.c_str());
  EXPECT_NEAR(c.width(), expected_width, g.resolution) << what;
  EXPECT_LE(r.path.length(), 1.10 * ref) << what;
  EXPECT_GE(r.path.length(), 0.999 * ref - g.resolution) << what << ": shorter than the shortest path?";
  EXPECT_LT((r.path.front() - start).norm(), 1e-9);
  EXPECT_LT((r.path.back() - goal).norm(), 1e-9);
}

}  // namespace

TEST(Planner, CorridorBetweenTwoWalls) {
  // A 1.2 m gap between y = 1.0 and y = 2.2, 8 m long; start and goal on its centre line.
  cp::OccupancyGrid g = test_maps::emptyMap(10.0, 3.2);
  test_maps::fillBox(g, 0.0, 0.0, 10.0, 1.0);
  test_maps::fillBox(g, 0.0, 2.2, 10.0, 3.2);
  expectKnownAnswer(g, Vec2(1.0, 1.6), Vec2(9.0, 1.6), 1.2, "two walls");
}

TEST(Planner, Doorway) {
  // Two 4 m x 4 m rooms, a wall at x = 4 with a 0.9 m door at y in [1.5, 2.4].
  cp::OccupancyGrid g = test_maps::emptyMap(8.0, 4.0);
  test_maps::fillBox(g, 4.0, 0.0, 4.1, 1.5);
  test_maps::fillBox(g, 4.0, 2.4, 4.1, 4.0);
  expectKnownAnswer(g, Vec2(2.0, 1.95), Vec2(6.0, 1.95), 0.9, "doorway");
}

TEST(Planner, UTurn) {
  // A U: up a 1.0 m channel, round the end of a dividing wall, back down.
  // Going round at the channels' full width costs more length than the
  // planner may spend, so the known answer is the widest corridor within its
  // length budget, computed here from the reference paths.
  cp::OccupancyGrid g = test_maps::emptyMap(3.2, 5.0);
  test_maps::fillBox(g, 1.05, 0.0, 2.15, 3.8);  // the divider, 1.1 m wide; channels x in [0.05,1.05] and [2.15,3.15]
  const Vec2 start(0.55, 0.7), goal(2.65, 0.7);
  const ClearanceField f(g);
  const double widest =
      2.0 * test_maps::widestWithin(f, start, goal, kRadius + 0.01, PlannerParams{}.length_slack, 0.5);
  EXPECT_GT(widest, 0.4);
  EXPECT_LT(widest, 1.0);
  expectKnownAnswer(g, start, goal, widest, "u-turn");
}

TEST(Planner, MaxWidthCapsTheClearanceItSeeks) {
  cp::OccupancyGrid g = test_maps::emptyMap(10.0, 4.0);
  PlannerParams p = fastParams();
  p.max_width = 0.8;
  Planner planner(g, p);
  const PlanResult r = planner.plan(Vec2(1.0, 2.0), Vec2(9.0, 2.0), kRadius);
  EXPECT_LE(r.planned_clearance, 0.4 + 1e-9);
  EXPECT_NEAR(r.path.length(), 8.0, 0.05);  // the straight line has it
}

TEST(Planner, SameSeedSamePath) {
  cp::OccupancyGrid g = test_maps::emptyMap(8.0, 6.0);
  test_maps::fillBox(g, 3.0, 0.0, 3.4, 4.0);
  test_maps::fillBox(g, 5.0, 2.0, 5.4, 6.0);
  // Not PRM*: OMPL grows its roadmap in a second thread, so how far it got when
  // the condition fires depends on scheduling.
  for (const char* algorithm : {"rrtconnect", "rrtstar", "informedrrtstar", "bitstar"}) {
    const auto run = [&](std::uint64_t seed) {
      PlannerParams p = fastParams();
      p.seed = seed;
      p.algorithm = algorithm;
      p.time_limit = 5.0;
      p.max_iterations = 1500;  // the optimisers stop here, long before the time limit
      // Compare OMPL's own paths: the lattice fallback would be deterministic anyway.
      p.tighten_passes = 0;
      p.lattice_fallback = false;
      Planner planner(g, p);
      const PlanResult r = planner.plan(Vec2(1.0, 1.0), Vec2(7.0, 5.0), kRadius);
      EXPECT_EQ(r.source, "ompl") << algorithm;
      return r.path.points();
    };
    const auto a = run(3), b = run(3), c = run(4);
    ASSERT_EQ(a.size(), b.size()) << algorithm;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i] - b[i]).norm(), 1e-12) << algorithm;
    bool differs = a.size() != c.size();
    for (std::size_t i = 0; !differs && i < a.size(); ++i) differs = (a[i] - c[i]).norm() > 1e-9;
    std::printf("%s: seed 3 twice identical, seed 4 %s\n", algorithm, differs ? "differs" : "is the same");
  }
}

TEST(Planner, BadStartOrGoalIsAnInputErrorNamingIt) {
  cp::OccupancyGrid g = test_maps::emptyMap(4.0, 4.0);
  test_maps::fillBox(g, 1.5, 1.5, 2.5, 2.5);
  Planner planner(g, fastParams());
  const auto message = [&](Vec2 s, Vec2 goal) -> std::string {
    try {
      planner.plan(s, goal, kRadius);
    } catch (const cp::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(Vec2(-1.0, 1.0), Vec2(3.5, 3.5)).find("start"), std::string::npos);
  EXPECT_NE(message(Vec2(-1.0, 1.0), Vec2(3.5, 3.5)).find("outside the map"), std::string::npos);
  EXPECT_NE(message(Vec2(0.5, 0.5), Vec2(2.0, 2.0)).find("goal"), std::string::npos);
  EXPECT_NE(message(Vec2(0.5, 0.5), Vec2(2.0, 2.0)).find("inside an obstacle"), std::string::npos);
  // Free, but too close to the wall for the object disc.
  EXPECT_NE(message(Vec2(0.1, 0.5), Vec2(3.5, 3.5)).find("too close"), std::string::npos);
  EXPECT_THROW(planner.plan(Vec2(0.5, 0.5), Vec2(3.5, 3.5), -0.1), cp::InputError);
  PlannerParams bad = fastParams();
  bad.algorithm = "astar";
  EXPECT_THROW(Planner(g, bad), cp::InputError);
  bad = fastParams();
  bad.time_limit = 0.0;
  EXPECT_THROW(Planner(g, bad), cp::InputError);
}

TEST(Planner, UnreachableGoalThrowsWithoutWaitingForTheTimeLimit) {
  cp::OccupancyGrid g = test_maps::emptyMap(6.0, 4.0);
  test_maps::fillBox(g, 3.0, 0.0, 3.1, 4.0);  // a wall right across
  PlannerParams p = fastParams();
  p.time_limit = 5.0;
  Planner planner(g, p);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(planner.plan(Vec2(1.0, 2.0), Vec2(5.0, 2.0), kRadius), Unreachable);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("unreachable detected in %.3f s (time limit 5 s)\n", s);
  EXPECT_LT(s, p.time_limit) << "the grid stage should prove it unreachable at once";
  // A gap narrower than the object: also unreachable.
  cp::OccupancyGrid g2 = test_maps::emptyMap(6.0, 4.0);
  test_maps::fillBox(g2, 3.0, 0.0, 3.1, 1.9);
  test_maps::fillBox(g2, 3.0, 2.1, 3.1, 4.0);
  Planner planner2(g2, p);
  EXPECT_THROW(planner2.plan(Vec2(1.0, 2.0), Vec2(5.0, 2.0), kRadius), Unreachable);
  EXPECT_NO_THROW(planner2.plan(Vec2(1.0, 2.0), Vec2(5.0, 2.0), 0.06));
}

TEST(Planner, ReplanFromADisplacedObject) {
  cp::OccupancyGrid g = test_maps::emptyMap(8.0, 4.0);
  test_maps::fillBox(g, 3.5, 0.0, 4.0, 2.5);
  Planner planner(g, fastParams());
  EXPECT_THROW(planner.replan(Vec2(1.0, 1.0)), cp::InputError);  // nothing planned yet
  const PlanResult first = planner.plan(Vec2(1.0, 1.0), Vec2(7.0, 1.0), kRadius);
  // The object drifted to 0.08 m from the wall: closer than its radius.
  const Vec2 drifted(3.42, 1.5);
  ASSERT_LT(planner.clearanceField().clearance(drifted), kRadius);
  const PlanResult r = planner.replan(drifted);
  EXPECT_LT((r.path.front() - drifted).norm(), 1e-9);
  EXPECT_LT((r.path.back() - Vec2(7.0, 1.0)).norm(), 1e-9);
  // After the first escape steps, the path keeps the object clear.
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    if (r.path.arcLength(i) > 0.1) {
      EXPECT_GE(r.clearance[i], kRadius) << i;
    }
  }
  std::printf("replan: %.1f ms, %.2f m (first plan %.1f ms)\n", 1e3 * r.planning_time_s, r.path.length(),
              1e3 * first.planning_time_s);
  // A new obstacle on the old route: setMap, then replan avoids it.
  test_maps::fillBox(g, 4.0, 2.5, 8.0, 2.6);  // closes the way along the top...
  test_maps::fillBox(g, 5.5, 0.0, 5.6, 2.5);  // ...and below: the goal is now walled in
  planner.setMap(g);
  EXPECT_THROW(planner.replan(Vec2(1.0, 1.0)), Unreachable);
}
