// A box within a robot's width of a wall or against the divider's end is
// first pushed out along it (tidy_staging_leg.hpp) and then delivered:
// without the staging leg the one too close to the divider's end had no
// corridor ("start too close") and the one by the wall a push the robot
// never got behind.
#include <gtest/gtest.h>

#include "pipeline/box_delivery.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tidy_drive.hpp"
#include "pipeline/tidy_session.hpp"
#include "pipeline/tidy_staging_leg.hpp"
#include "planning/clearance_field.hpp"
#include "planning/planner.hpp"
#include "tidy_scene.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

BoxDeliveryRoom oneBox(const Vec2& at, const Pose2& robot) {
  BoxDeliveryRoom bench = makeBoxDelivery(BoxDeliveryLayout::Divider, false, 1);
  bench.room.objects.resize(1);
  bench.room.objects[0].start = Pose2{at.x(), at.y(), 0.0};
  bench.room.robot_start = robot;
  return bench;
}

TidyResult tidyOne(const std::string& name, const BoxDeliveryRoom& bench) {
  const std::string dir = test::tidyDir(name);
  Scene scene = loadScene(test::writeTidyScene(dir, ""));
  scene.sim.seed = scene.planner.seed = 1;
  scene.planner.length_slack = 0.5;  // as tidy --benchmark
  TidyOptions opts;
  opts.push_outputs = false;
  opts.attempts = 1;
  opts.sensing = "noisy";
  return runTidy(scene, bench.room, opts, dir + "/out");
}

constexpr double kRobotRadius = 0.23;

}  // namespace

TEST(TidyStagingLeg, ABoxAgainstTheDividersEndIsPushedOutAlongIt) {
  // 0.28 m from the end's face (x = 2.0), where the 0.311 m disc needs 0.321 m.
  const BoxDeliveryRoom bench = oneBox(Vec2(1.72, 2.5), Pose2{1.0, 1.0, 0.0});
  const planning::ClearanceField field(bench.room.map);
  const double r_o = bench.room.objects[0].radius(), need = r_o + 0.01;
  const Vec2 at = bench.room.objects[0].start.position(), goal(9.25, 4.25);
  ASSERT_LT(field.clearance(at), need);
  const StagingLegParams p;
  const std::optional<planning::PlanResult> leg = stagingLeg(field, at, goal, r_o, kRobotRadius, need, p);
  ASSERT_TRUE(leg.has_value());
  EXPECT_NEAR(leg->path.length(), p.length, 1e-6);
  EXPECT_GE(field.clearance(leg->path.back()), need + p.gained);
  for (std::size_t k = 0; k < leg->path.size(); ++k) {
    EXPECT_GE(field.clearance(leg->path[k]), field.clearance(at) - 1e-3) << k;
    EXPECT_DOUBLE_EQ(leg->clearance[k], std::max(need, field.clearance(leg->path[k])));
  }
  // Pushed from straight behind, where the robot fits.
  const Vec2 d = (leg->path.back() - at).normalized();
  EXPECT_GE(field.clearance(at - (r_o + kRobotRadius + 0.03) * d), kRobotRadius);
}

TEST(TidyStagingLeg, NoLegWhereNoDirectionLeavesRoom) {
  // A box in a pocket just larger than itself: every way out comes closer to a wall.
  OccupancyGrid g;
  g.resolution = 0.05;
  g.width = g.height = 20;
  g.cells.assign(400, 0);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x)
      if (x < 3 || y < 3 || x > 16 || y > 16) g.cells[static_cast<std::size_t>(y) * 20 + x] = 1;
  const planning::ClearanceField field(g);
  EXPECT_FALSE(stagingLeg(field, Vec2(0.5, 0.5), Vec2(2.0, 0.5), 0.311, kRobotRadius, 0.321, StagingLegParams{}));
}

TEST(TidyStagingLeg, ABoxAgainstTheDividersEndIsDelivered) {
  const TidyResult r = tidyOne("staging_end", oneBox(Vec2(1.72, 2.5), Pose2{1.0, 1.0, 0.0}));
  EXPECT_EQ(r.delivered, 1) << r.objects[0].reason;
  EXPECT_EQ(r.static_violations, 0);
}

TEST(TidyStagingLeg, ABoxFifteenCentimetresFromAWallIsDelivered) {
  // By the left wall above the divider, its disc 0.15 m from it, its way
  // east to the receptacle: the robot does not fit behind it for that push.
  const Vec2 at(0.311 + 0.15, 3.8);
  const BoxDeliveryRoom bench = oneBox(at, Pose2{3.0, 3.5, 0.0});
  planning::PlannerParams pp;
  pp.length_slack = 0.5;
  planning::Planner planner(bench.room.map, pp);
  const Path way = planner.plan(at, Vec2(9.25, 4.25), 0.311).path;
  const Vec2 ahead = way.pointAt(0.3);
  ASSERT_FALSE(robotFitsBehind(planner.clearanceField(), at, ahead, 0.311, kRobotRadius, 0.0));  // the premise
  const TidyResult r = tidyOne("staging_wall", bench);
  EXPECT_EQ(r.delivered, 1) << r.objects[0].reason;
  EXPECT_EQ(r.static_violations, 0);
}

TEST(TidyStagingLeg, ABoxFlushAlongAFaceLeavesItOnALongerShallowLeg) {
  // 0.28 m below the divider's lower face (y = 2.25), far from its end, its
  // way west along it: the robot fits behind it only for a direction a few
  // degrees off the face, which gains the room over more than 0.8 m (no
  // 0.8 m leg had it: "start too close", given up).
  const BoxDeliveryRoom bench = oneBox(Vec2(5.0, 1.97), Pose2{7.0, 1.0, 0.0});
  const planning::ClearanceField field(bench.room.map);
  const double r_o = bench.room.objects[0].radius(), need = r_o + 0.01;
  const Vec2 at = bench.room.objects[0].start.position();
  ASSERT_LT(field.clearance(at), need);
  const StagingLegParams p;
  const std::optional<planning::PlanResult> leg = stagingLeg(field, at, Vec2(2.0, 1.97), r_o, kRobotRadius, need, p);
  ASSERT_TRUE(leg.has_value());
  EXPECT_GT(leg->path.length(), p.length + 0.1);
  EXPECT_LE(leg->path.length(), p.most + 1e-6);
  EXPECT_GE(field.clearance(leg->path.back()), need + p.gained);
  EXPECT_LT(leg->path.back().x(), at.x());  // along the face, the way it was going
  for (std::size_t k = 0; k < leg->path.size(); ++k)
    EXPECT_GE(field.clearance(leg->path[k]), field.clearance(at) - 1e-3) << k;
  const Vec2 d = (leg->path.back() - at).normalized();
  EXPECT_GE(field.clearance(at - (r_o + kRobotRadius + 0.03) * d), kRobotRadius);
}

