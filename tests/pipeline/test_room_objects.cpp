// The pieces of a tidy run: the scene's objects: and receptacle: keys, the
// receptacle's slots, the order, the planning map with the other objects,
// the distance readings on room objects dropped.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "pipeline/receptacle_slots.hpp"
#include "pipeline/room_range_filter.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tidy_drive.hpp"
#include "pipeline/tidy_obstacles.hpp"
#include "pipeline/tidy_order.hpp"
#include "planning/planner.hpp"
#include "tidy_scene.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

std::string loadError(const std::string& name, const std::string& tail) {
  const std::string dir = test::tidyDir(name);
  try {
    loadScene(test::writeTidyScene(dir, tail));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RoomObjects, SceneReadsObjectsAndReceptacle) {
  const std::string dir = test::tidyDir("keys");
  const Scene s = loadScene(test::writeTidyScene(dir, R"(objects:
  - {tag: 4, name: tin, radius: 0.07, object: small_cylinder, start: [1.0, 2.6, 0.3]}
  - {tag: 5, goal: [2.0, 1.0]}
receptacle: {rectangle: [4.5, 3.5, 5.5, 4.5], takes_away: true}
)"));
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].tag, 4);
  EXPECT_EQ(s.objects[0].name, "tin");
  EXPECT_DOUBLE_EQ(*s.objects[0].radius, 0.07);
  EXPECT_FALSE(s.objects[0].goal);
  EXPECT_EQ(*s.objects[0].sim_object, "small_cylinder");
  EXPECT_DOUBLE_EQ(s.objects[0].start->yaw, 0.3);
  EXPECT_EQ(s.objects[1].name, "object5");
  ASSERT_TRUE(s.receptacle);
  EXPECT_TRUE(s.receptacle->takes_away);
  EXPECT_NEAR(s.receptacle->area(), 1.0, 1e-12);
  EXPECT_TRUE(s.receptacle->contains(Vec2(5.0, 4.0)));
  EXPECT_FALSE(s.receptacle->contains(Vec2(4.4, 4.0)));
}

TEST(RoomObjects, BadKeysNameFileAndKey) {
  std::string e = loadError("typo", "objects:\n  - {tag: 2, goal: [1.0, 1.0], stat: [1, 1]}\n");
  EXPECT_NE(e.find("scene.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("objects[0].stat"), std::string::npos) << e;
  EXPECT_NE(e.find("start"), std::string::npos) << e;  // the suggestion
  e = loadError("twice", "objects:\n  - {tag: 2, goal: [1.0, 1.0]}\n  - {tag: 2, goal: [2.0, 1.0]}\n");
  EXPECT_NE(e.find("objects[1].tag"), std::string::npos) << e;
  e = loadError("nogoal", "objects:\n  - {tag: 2}\n");
  EXPECT_NE(e.find("objects[0].goal: missing"), std::string::npos) << e;
  e = loadError("robot_tag", "objects:\n  - {tag: 0, goal: [1.0, 1.0]}\n");
  EXPECT_NE(e.find("objects[0].tag"), std::string::npos) << e;
  EXPECT_NE(e.find("robot"), std::string::npos) << e;
  e = loadError("offmap", "objects:\n  - {tag: 2, goal: [40.0, 1.0]}\n");
  EXPECT_NE(e.find("objects[0].goal"), std::string::npos) << e;
  EXPECT_NE(e.find("outside the map"), std::string::npos) << e;
  e = loadError("flat", "objects:\n  - {tag: 2}\nreceptacle: {rectangle: [4.0, 3.0, 4.0, 4.0]}\n");
  EXPECT_NE(e.find("receptacle.rectangle"), std::string::npos) << e;
  e = loadError("both", "objects:\n  - {tag: 2}\nreceptacle: {rectangle: [4, 3, 5, 4], polygon: [[4, 3], [5, 3], [5, 4]]}\n");
  EXPECT_NE(e.find("receptacle.rectangle"), std::string::npos) << e;
}

TEST(RoomObjects, ReceptacleSlotsFitInsideApartAndFillDeepestFirst) {
  Receptacle r;
  r.polygon = {{8.5, 3.5}, {10.0, 3.5}, {10.0, 5.0}, {8.5, 5.0}};
  const double radius = 0.2, gap = 0.06;
  const std::vector<Vec2> slots = receptacleSlots(r, radius, gap);
  ASSERT_EQ(slots.size(), 9u);  // 3 x 3 discs of 0.4 m with 6 cm between them in 1.5 m
  for (std::size_t i = 0; i < slots.size(); ++i) {
    EXPECT_GE(slots[i].x() - radius, 8.5 - 1e-9);
    EXPECT_LE(slots[i].y() + radius, 5.0 + 1e-9);
    for (std::size_t j = i + 1; j < slots.size(); ++j) EXPECT_GE((slots[i] - slots[j]).norm(), 2 * radius + gap - 1e-9);
  }
  std::vector<bool> taken(slots.size(), false);
  const Vec2 room_centre(5.0, 2.5);
  const auto first = deepestFreeSlot(slots, taken, room_centre);
  ASSERT_TRUE(first);
  EXPECT_GT(slots[*first].x(), 9.5);  // the corner's slot
  EXPECT_GT(slots[*first].y(), 4.5);
  taken[*first] = true;
  const auto second = deepestFreeSlot(slots, taken, room_centre);
  ASSERT_TRUE(second);
  EXPECT_NE(*second, *first);
  std::fill(taken.begin(), taken.end(), true);
  EXPECT_FALSE(deepestFreeSlot(slots, taken, room_centre));
  EXPECT_TRUE(receptacleSlots(r, 0.8, gap).empty());  // a disc wider than the receptacle
}

TEST(RoomObjects, NextIsTheCheapestTravelPlusPush) {
  const Vec2 robot(0.0, 0.0);
  // Near but far from its goal, against farther but close to its goal.
  std::vector<TidyCandidate> c{{0, Vec2(1.0, 0.0), Vec2(6.0, 0.0)}, {1, Vec2(2.0, 0.0), Vec2(2.5, 0.0)}};
  EXPECT_EQ(nextToDeliver(robot, c), 1);
  c[1].goal = Vec2(9.0, 0.0);
  EXPECT_EQ(nextToDeliver(robot, c), 0);
  EXPECT_EQ(nextToDeliver(robot, {}), -1);
}

TEST(RoomObjects, OtherObjectsAreObstaclesButNeverOverThePushedOne) {
  OccupancyGrid g;
  g.width = g.height = 100;
  g.resolution = 0.05;
  g.cells.assign(10000, 0);
  MovingObstacle other;
  other.position = Vec2(2.0, 2.0);
  other.radius = 0.3;
  auto blockedAt = [](const OccupancyGrid& m, const Vec2& p) {
    int cx = 0, cy = 0;
    m.worldToCell(p, cx, cy);
    return m.blocked(cx, cy);
  };
  const OccupancyGrid far = mapWithObjects(g, {other}, Vec2(4.0, 4.0), 0.2, 0.05, 0.02);
  EXPECT_TRUE(blockedAt(far, Vec2(2.0, 2.33)));   // radius + margin
  EXPECT_FALSE(blockedAt(far, Vec2(2.0, 2.40)));
  // Shoved against the pushed object: the disc stops short of the pushed one's.
  const OccupancyGrid near = mapWithObjects(g, {other}, Vec2(2.0, 2.55), 0.2, 0.05, 0.02);
  EXPECT_TRUE(blockedAt(near, Vec2(2.0, 2.2)));
  EXPECT_FALSE(blockedAt(near, Vec2(2.0, 2.36)));
}

TEST(RoomObjects, ANeighbourTouchingThePushedObjectLeavesItsStartFree) {
  // Two Bench-Push boxes (bounding discs 0.311 m) touching: drawn in cells,
  // the neighbour's disc reached a cell past its radius and the planner
  // refused the pushed box's start ("start too close to an obstacle",
  // clearance 0.31 m where 0.321 m is needed).
  OccupancyGrid g;
  g.width = g.height = 100;
  g.resolution = 0.05;
  g.cells.assign(10000, 0);
  const double r = 0.311;
  planning::PlannerParams pp;
  for (const double angle : {0.0, 0.4, 0.8, 1.2}) {
    const Vec2 pushed(2.5, 2.5);
    MovingObstacle other;
    other.position = pushed + 2.0 * r * Vec2(std::cos(angle), std::sin(angle));
    other.radius = r;
    const OccupancyGrid map = mapWithObjects(g, {other}, pushed, r, 0.05, 2.0 * pp.collision_margin);
    planning::Planner planner(map, pp);
    EXPECT_NO_THROW(planner.plan(pushed, Vec2(0.8, 0.8), r)) << "angle " << angle;
  }
}

TEST(RoomObjects, StagingPointsStartStraightBehindThenCloserOrTurned) {
  const Vec2 at(2.0, 1.0), ahead(3.0, 1.0);  // pushed towards +x
  const double r_o = 0.3, r_r = 0.23;
  const std::vector<Vec2> p = stagingPoints(at, ahead, r_o, r_r);
  ASSERT_EQ(p.size(), 15u);
  EXPECT_NEAR((p[0] - Vec2(2.0 - (r_o + r_r + 0.15), 1.0)).norm(), 0.0, 1e-12);  // best: straight behind
  for (const Vec2& q : p) {
    EXPECT_LT(q.x(), at.x());  // always behind the object
    const double d = (q - at).norm() - r_o - r_r;
    EXPECT_TRUE(std::fabs(d - 0.15) < 1e-9 || std::fabs(d - 0.08) < 1e-9 || std::fabs(d - 0.03) < 1e-9) << d;
    EXPECT_LE(std::fabs(std::atan2(at.y() - q.y(), at.x() - q.x())), 0.6 + 1e-9);
  }
  EXPECT_NEAR((p.back() - at).norm(), r_o + r_r + 0.03, 1e-9);  // the last: closest
}

namespace {

// One tick with the robot at the origin facing +x and two readings.
struct FixedSource : StateSource {
  bool next(TickState& out) override {
    out.robot = Pose2{0.0, 0.0, 0.0};
    out.movers.ranges = {{0.0, 0.1, 0.3}, {kPi / 2, 0.1, 0.3}};
    return true;
  }
};

}  // namespace

TEST(RoomObjects, DistanceReadingsOnRoomObjectsAreDropped) {
  FixedSource inner;
  MovingObstacle box;
  box.position = Vec2(0.55, 0.0);  // ahead: the reading ends at 0.33 m, on its rim (radius 0.22)
  box.radius = 0.22;
  RoomRangeFilter f(inner, [&] { return std::vector<MovingObstacle>{box}; }, 0.23, 0.05);
  TickState st;
  ASSERT_TRUE(f.next(st));
  EXPECT_DOUBLE_EQ(st.movers.ranges[0].distance, 0.3);  // on the box: nothing in range
  EXPECT_DOUBLE_EQ(st.movers.ranges[1].distance, 0.1);  // to the left: still seen
  EXPECT_EQ(f.dropped(), 1);
}
