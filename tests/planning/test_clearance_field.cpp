#include <gtest/gtest.h>

#include "planning/clearance_field.hpp"
#include "test_maps.hpp"

using cp::Vec2;
using namespace cp::planning;

TEST(ClearanceField, CentreOfACorridorIsHalfTheGap) {
  // Walls: y < 1.0 and y >= 2.3 are obstacle: a gap of 1.3 m.
  cp::OccupancyGrid g = test_maps::emptyMap(6.0, 3.0);
  test_maps::fillBox(g, 0.0, 0.0, 6.0, 1.0);
  test_maps::fillBox(g, 0.0, 2.3, 6.0, 3.0);
  const ClearanceField f(g);
  EXPECT_NEAR(f.clearance(Vec2(3.0, 1.65)), 0.65, 1e-6);   // on the ridge, between cell centres
  EXPECT_NEAR(f.clearance(Vec2(3.0, 1.2)), 0.2, 1e-6);
  EXPECT_NEAR(f.clearance(Vec2(3.013, 1.437)), 0.437, 1e-6);  // sub-cell position
  EXPECT_LT(f.clearance(Vec2(3.0, 0.8)), 0.0);              // inside the wall
  EXPECT_NEAR(f.clearance(Vec2(3.0, 0.8)), -0.2, 1e-6);
  EXPECT_LT(f.clearance(Vec2(-1.0, 1.6)), 0.0);             // outside the map
  const Vec2 up = f.gradient(Vec2(3.0, 1.2));
  EXPECT_NEAR(up.x(), 0.0, 1e-9);
  EXPECT_NEAR(up.y(), 1.0, 1e-9);
  const Vec2 down = f.gradient(Vec2(3.0, 2.1));
  EXPECT_NEAR(down.y(), -1.0, 1e-9);
  const Vec2 out_of_wall = f.gradient(Vec2(3.0, 0.8));
  EXPECT_NEAR(out_of_wall.y(), 1.0, 1e-9);
  EXPECT_NEAR(f.maxClearance(), 0.625, 1e-6);  // the best cell centre is a quarter cell off the ridge
}

TEST(ClearanceField, CornerDistanceIsEuclidean) {
  cp::OccupancyGrid g = test_maps::emptyMap(4.0, 4.0);
  test_maps::fillBox(g, 2.0, 2.0, 2.5, 2.5);
  const ClearanceField f(g);
  // From (1.7, 1.6) the nearest point of the box is its corner (2.0, 2.0).
  EXPECT_NEAR(f.clearance(Vec2(1.7, 1.6)), std::hypot(0.3, 0.4), 1e-6);
  const Vec2 grad = f.gradient(Vec2(1.7, 1.6));
  EXPECT_NEAR(grad.x(), -0.6, 1e-6);
  EXPECT_NEAR(grad.y(), -0.8, 1e-6);
}

TEST(ClearanceField, SegmentChecksCatchAThinWall) {
  cp::OccupancyGrid g = test_maps::emptyMap(4.0, 2.0);
  test_maps::fillBox(g, 2.0, 0.0, 2.05, 1.5);  // one cell thick
  const ClearanceField f(g);
  EXPECT_FALSE(f.segmentClear(Vec2(1.0, 0.5), Vec2(3.0, 0.5), 0.01));
  EXPECT_TRUE(f.segmentClear(Vec2(1.0, 1.8), Vec2(3.0, 1.8), 0.1));
  EXPECT_FALSE(f.segmentClear(Vec2(1.0, 1.8), Vec2(3.0, 1.8), 0.4));
  EXPECT_NEAR(f.minClearanceOnSegment(Vec2(1.0, 1.8), Vec2(3.0, 1.8)), 0.15, 0.02);
}

TEST(ClearanceField, HonoursOriginYaw) {
  cp::OccupancyGrid g = test_maps::emptyMap(4.0, 2.0);
  g.origin = cp::Pose2{10.0, 5.0, M_PI / 2};  // map +x is world +y
  const ClearanceField f(g);
  // Map-local (2.0, 1.0) is the map's centre: 0.95 m from the long walls.
  const Vec2 centre = g.origin.transformToWorld(Vec2(2.0, 1.0));
  EXPECT_NEAR(f.clearance(centre), 0.95, 1e-6);
  // Its gradient near the local y=0 wall points along local +y = world -x.
  const Vec2 grad = f.gradient(g.origin.transformToWorld(Vec2(2.0, 0.3)));
  EXPECT_NEAR(grad.x(), -1.0, 1e-9);
  EXPECT_NEAR(grad.y(), 0.0, 1e-9);
}
