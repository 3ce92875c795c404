// The static-obstacle watch tells a push that grazes a column from one
// whose disc is only past the corridor's edge in open floor, and judges a
// shaped object by its footprint, not its bounding circle; and a long push
// that turns is cut into legs at its turn.
#include <gtest/gtest.h>

#include <cmath>

#include "core/corridor.hpp"
#include "pipeline/push_judge.hpp"
#include "pipeline/push_legs.hpp"
#include "pipeline/static_contact.hpp"
#include "sim/object_set.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

// A 6 x 4 m floor (0.05 m cells) with a 1 x 1 m column at x 2.5..3.5, y 2.5..3.5.
OccupancyGrid floorWithColumn() {
  OccupancyGrid g;
  g.resolution = 0.05;
  g.width = 120;
  g.height = 80;
  g.origin = Pose2{0.0, 0.0, 0.0};
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Vec2 c = g.cellCentre(cx, cy);
      if (c.x() > 2.5 && c.x() < 3.5 && c.y() > 2.5 && c.y() < 3.5) g.cells[static_cast<std::size_t>(cy) * g.width + cx] = 1;
    }
  return g;
}

constexpr double kRobot = 0.23, kObject = 0.2;

// The benchmark's box: a 0.44 m square, bounding circle 0.311 m.
sim::ObjectSpec benchmarkBox() {
  sim::ObjectSpec box;
  box.name = "box";
  box.parts = {sim::makeBoxPart(0.44, 0.44)};
  sim::finalizeObjectSpec(box, "test box");
  return box;
}

}  // namespace

TEST(StaticContact, AnObjectGrazingAColumnCounts) {
  StaticContactWatch watch(floorWithColumn(), kRobot, kObject);
  // The object's disc passes 2 cm into the column's bottom face (y = 2.5).
  for (double x = 1.0; x <= 4.0; x += 0.05) watch.look(Vec2(x, 1.4), Vec2(x, 2.5 - kObject + 0.02));
  EXPECT_TRUE(watch.touched());
  EXPECT_NEAR(watch.deepest(), 0.02, 0.006);
}

TEST(StaticContact, ADiscPastTheCorridorsEdgeInOpenFloorDoesNot) {
  // A corridor 0.5 m wide along y = 1.0; the object strays 0.3 m off it,
  // far from the column: the judge calls it a violation, the watch not.
  const Corridor corridor(Path({Vec2(0.5, 1.0), Vec2(5.5, 1.0)}), 0.5, kRobot, kObject);
  PushJudge judge(corridor, kRobot, kObject);
  StaticContactWatch watch(floorWithColumn(), kRobot, kObject);
  for (double x = 1.0; x <= 5.0; x += 0.05) {
    const double off = x > 3.0 ? 0.3 : 0.0;
    const Vec2 robot(x - 0.45, 1.0 + off), object(x, 1.0 + off);
    judge.update(robot, object);
    watch.look(robot, object);
  }
  EXPECT_TRUE(judge.violated());
  EXPECT_FALSE(watch.touched());
  EXPECT_DOUBLE_EQ(watch.deepest(), 0.0);
}

TEST(StaticContact, TheRobotAgainstAWallCountsToo) {
  StaticContactWatch watch(floorWithColumn(), kRobot, kObject);
  watch.look(Vec2(2.5 - kRobot + 0.015, 3.0), Vec2(1.5, 3.0));  // robot 1.5 cm into the column's left face
  EXPECT_TRUE(watch.touched());
  // Which disc, how deep and where: the robot's, not the object's.
  EXPECT_NEAR(watch.robotReach().depth, 0.015, 0.006);
  EXPECT_NEAR(watch.robotReach().at.x(), 2.5 - kRobot + 0.015, 1e-9);
  EXPECT_DOUBLE_EQ(watch.objectReach().depth, 0.0);
  EXPECT_NE(watch.describe().find("robot's disc"), std::string::npos) << watch.describe();
}

TEST(StaticContact, ASquareBoxWithASide1cmOffAWallIsNoViolation) {
  const sim::ObjectSpec box = benchmarkBox();
  ASSERT_NEAR(box.bounding_radius, 0.311, 0.001);
  StaticContactWatch watch(floorWithColumn(), kRobot, box);
  // Pushed along the bottom wall (y = 0), its lower side 1 cm above it: the
  // bounding circle reaches 0.311 - 0.23 = 8 cm into the wall, the square not.
  for (double x = 1.0; x <= 2.0; x += 0.05) watch.look(Vec2(x - 0.5, 0.35), Vec2(x, 0.22 + 0.01), 0.0);
  EXPECT_FALSE(watch.touched()) << watch.describe();
  EXPECT_LE(watch.objectReach().depth, 0.0);
  // The circle's judge, kept beside it, calls it one (the count before shapes).
  EXPECT_TRUE(watch.touchedCircle());
  EXPECT_NEAR(watch.circleReach().depth, 0.081, 0.002);
}

TEST(StaticContact, ASquareBoxsCorner2cmIntoAColumnIsOne) {
  const sim::ObjectSpec box = benchmarkBox();
  StaticContactWatch watch(floorWithColumn(), kRobot, box);
  // First along the wall as above (the circle 8 cm in, the square clear) ...
  for (double x = 1.0; x <= 2.0; x += 0.05) watch.look(Vec2(x - 0.5, 0.35), Vec2(x, 0.23), 0.0);
  EXPECT_FALSE(watch.touched());
  // ... then turned 45 degrees, its corner 2 cm into the column's left face
  // (x = 2.5) at y = 3.0.
  const double half_diagonal = 0.22 * std::sqrt(2.0);
  watch.look(Vec2(1.5, 3.0), Vec2(2.52 - half_diagonal, 3.0), M_PI / 4);
  EXPECT_TRUE(watch.touched());
  // How deep and where: the corner's 2 cm (the circle's judge says 8 cm,
  // from the wall), at the corner.
  EXPECT_NEAR(watch.deepest(), 0.02, 0.003);
  EXPECT_NEAR(watch.objectReach().point.x(), 2.52, 0.005);
  EXPECT_NEAR(watch.objectReach().point.y(), 3.0, 0.005);
  EXPECT_NEAR(watch.objectReach().at.x(), 2.52 - half_diagonal, 1e-9);
  EXPECT_NEAR(watch.circleReach().depth, 0.081, 0.002);
  EXPECT_NE(watch.describe().find("footprint"), std::string::npos) << watch.describe();
}

TEST(StaticContact, AFootprintFollowsTheObjectsYawAndItsOffsetCircle) {
  // A 0.6 x 0.2 m bar whose body origin is at its end (bounding centre
  // (0.3, 0)): along the wall it is clear 5 cm above it, across (yaw 90
  // deg, its centre 0.35 m above the wall) its end reaches 5 cm below it.
  sim::ObjectSpec bar;
  bar.name = "bar";
  bar.parts = {sim::makeBoxPart(0.6, 0.2, Vec2(0.3, 0.0))};
  sim::finalizeObjectSpec(bar, "test bar");
  const planning::ClearanceField field(floorWithColumn());
  EXPECT_NEAR(footprintReach(field, bar, Vec2(1.0, 0.15), 0.0), -0.05, 0.002);
  Vec2 deepest;
  EXPECT_NEAR(footprintReach(field, bar, Vec2(1.0, 0.25), M_PI / 2, &deepest), 0.05, 0.002);
  EXPECT_NEAR(deepest.y(), -0.05, 0.002);
  // A circle object stays a circle: a disc of 0.2 m 2 cm into the wall.
  sim::ObjectSpec disc;
  disc.name = "disc";
  disc.parts = {sim::makeCirclePart(0.2)};
  sim::finalizeObjectSpec(disc, "test disc");
  EXPECT_NEAR(footprintReach(field, disc, Vec2(1.0, 0.18), 1.0), 0.02, 0.002);
}

TEST(PushLegs, AStraightPushIsWholeATurningOneEndsAtItsTurn) {
  const Path straight = Path({Vec2(0.0, 0.0), Vec2(6.0, 0.0)}).resampled(0.05);
  EXPECT_FALSE(firstLegEnd(straight, LegParams{}));
  // An L: 4 m east, then 3 m north: the first leg ends at the corner.
  const Path ell = Path({Vec2(0.0, 0.0), Vec2(4.0, 0.0), Vec2(4.0, 3.0)}).resampled(0.05);
  const auto end = firstLegEnd(ell, LegParams{});
  ASSERT_TRUE(end);
  EXPECT_LT((ell[*end] - Vec2(4.0, 0.0)).norm(), 0.25);
  // A turn within the last metre: pushed whole.
  const Path hook = Path({Vec2(0.0, 0.0), Vec2(4.0, 0.0), Vec2(4.0, 0.6)}).resampled(0.05);
  EXPECT_FALSE(firstLegEnd(hook, LegParams{}));
}
