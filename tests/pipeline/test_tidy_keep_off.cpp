// A push's path keeps off walls and static obstacles by more than the
// object's own disc where the room allows (tidy_push_plan.hpp, KeepOff): round the
// divider's end of Box-Delivery's room (a U) the box passes the end wide
// instead of at the clearance of the path's narrowest place, and is
// delivered without reaching into the divider.
#include <gtest/gtest.h>

#include "pipeline/box_delivery.hpp"
#include "pipeline/tidy_obstacles.hpp"
#include "pipeline/tidy_push_plan.hpp"
#include "pipeline/tidy_session.hpp"
#include "planning/planner.hpp"
#include "pipeline/scene.hpp"
#include "tidy_scene.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

// The divider's end: the corner of its lower face, (2.0, 2.25) m.
double fromDividerEnd(const Path& p) {
  double best = 1e9;
  for (const Vec2& q : p.points()) {
    const double dx = std::max(0.0, 2.0 - q.x());
    const double dy = std::max({0.0, 2.25 - q.y(), q.y() - 2.75});
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

// One box of the divider room 0.36 m from the bottom wall (the bare disc
// needs 0.321 m): its bare path keeps no more anywhere, so it rounds the
// divider's end 0.36 m from it.
BoxDeliveryRoom oneBoxByTheWall(const Vec2& at) {
  BoxDeliveryRoom bench = makeBoxDelivery(BoxDeliveryLayout::Divider, false, 1);
  bench.room.objects.resize(1);
  bench.room.objects[0].start = Pose2{at.x(), at.y(), 0.0};
  bench.room.robot_start = Pose2{at.x() + 1.2, 0.8, 0.0};
  return bench;
}

}  // namespace

TEST(TidyKeepOff, ThePathRoundTheDividersEndKeepsTheWiderDiscsRoom) {
  const BoxDeliveryRoom bench = oneBoxByTheWall(Vec2(5.0, 0.36));
  planning::PlannerParams pp;
  pp.length_slack = 0.5;
  planning::Planner planner(bench.room.map, pp);
  const KeepOff keep;
  planning::Planner wider(withStaticGrown(bench.room.map, bench.room.map, keep.extra), pp);
  const double r = bench.room.objects[0].radius();
  const Vec2 at = bench.room.objects[0].start.position(), goal(9.25, 4.25);
  const planning::PlanResult bare = planner.plan(at, goal, r);
  const planning::PlanResult wide = planKeepingOff(planner, wider, at, goal, r, keep);
  // The premise: the bare path rounds the end at about the start's clearance.
  EXPECT_LT(fromDividerEnd(bare.path), 0.45);
  EXPECT_GE(fromDividerEnd(wide.path), r + keep.extra - 0.03);  // within about half a cell
  EXPECT_LE(wide.path.length(), keep.most_longer * bare.path.length());
  EXPECT_LT((wide.path.front() - at).norm(), 1e-9);
  EXPECT_LT((wide.path.back() - goal).norm(), 1e-9);
  ASSERT_EQ(wide.clearance.size(), wide.path.size());
  EXPECT_NEAR(wide.clearance.front(), 0.36, 0.03);  // the bare map's clearance, not the wider disc's
}

TEST(TidyKeepOff, ABoxPushedRoundTheDividersEndIsDeliveredWithoutReachingIntoIt) {
  const std::string dir = test::tidyDir("keep_off");
  Scene scene = loadScene(test::writeTidyScene(dir, ""));
  scene.sim.seed = scene.planner.seed = 1;
  scene.planner.length_slack = 0.5;  // as tidy --benchmark
  const BoxDeliveryRoom bench = oneBoxByTheWall(Vec2(5.0, 0.36));
  TidyOptions opts;
  opts.push_outputs = false;
  opts.attempts = 1;
  opts.sensing = "noisy";
  const TidyResult res = runTidy(scene, bench.room, opts, dir + "/out");
  EXPECT_EQ(res.delivered, 1) << res.objects[0].reason;
  EXPECT_EQ(res.static_violations, 0);
  EXPECT_EQ(res.static_violations_circle, 0);
}
