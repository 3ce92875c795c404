// The shipped maps: collision-free paths and their quality against a
// reference computed here.
#include <gtest/gtest.h>

#include <filesystem>

#include "planning/corridor_builder.hpp"
#include "planning/map_io.hpp"
#include "planning/planner.hpp"
#include "test_maps.hpp"

using cp::Vec2;
using namespace cp::planning;

namespace {
struct Case {
  const char* map;
  Vec2 start, goal;
};

void runCase(const Case& c) {
  const cp::OccupancyGrid g = loadMap(std::filesystem::path(CP_SOURCE_DIR) / "data" / "maps" / c.map);
  PlannerParams p;
  p.time_limit = 0.5;
  Planner planner(g, p);
  const PlanResult r = planner.plan(c.start, c.goal, 0.12);
  const ClearanceField& f = planner.clearanceField();
  for (std::size_t i = 1; i < r.path.size(); ++i)
    ASSERT_GE(f.minClearanceOnSegment(r.path[i - 1], r.path[i]), 0.12) << c.map << " segment " << i;
  const double ref = test_maps::referenceLength(f, c.start, c.goal, 0.13);
  const cp::Corridor corridor = buildCorridor(r, 0.23, 0.12);
  std::printf("[%s] %.2f m (reference %.2f, ratio %.3f), width %.3f m, %.1f ms, source %s\n", c.map,
              r.path.length(), ref, r.path.length() / ref, corridor.width(), 1e3 * r.planning_time_s,
              r.source.c_str());
  EXPECT_LE(r.path.length(), 1.10 * ref) << c.map;
  EXPECT_GE(corridor.width(), 2 * 0.13 - 1e-6);
}
}  // namespace

TEST(PlannerMaps, Room) { runCase({"room.yaml", Vec2(0.9, 1.1), Vec2(5.0, 3.6)}); }
TEST(PlannerMaps, Home) { runCase({"home.yaml", Vec2(1.0, 2.0), Vec2(10.5, 7.0)}); }
TEST(PlannerMaps, Warehouse) { runCase({"warehouse.yaml", Vec2(2.0, 5.0), Vec2(38.0, 35.0)}); }

TEST(PlannerMaps, RoomDemoCorridorHoldsTheRobotBesideTheObject) {
  const cp::OccupancyGrid g = loadMap(std::filesystem::path(CP_SOURCE_DIR) / "data" / "maps" / "room.yaml");
  Planner planner(g, PlannerParams{});
  const PlanResult r = planner.plan(Vec2(0.9, 1.1), Vec2(5.0, 3.6), 0.12);
  const cp::Corridor c = buildCorridor(r, 0.23, 0.12);
  std::printf("room demo corridor: width %.3f m, zeta %.3f\n", c.width(), c.zeta());
  EXPECT_GE(c.width(), 1.4);
  EXPECT_LE(c.width(), 1.8);
}
