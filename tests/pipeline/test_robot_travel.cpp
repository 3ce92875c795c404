// The robot's way across a room between two pushes: along the path to its
// end, facing the object, halted there; the operator's stop ends it at once.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "pipeline/robot_travel.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "robot_io/stop_guard.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

sim::ObjectSpec box() {
  sim::ObjectSpec o;
  o.name = "box";
  o.parts = {sim::makeBoxPart(0.3, 0.3)};
  sim::finalizeObjectSpec(o, "box");
  return o;
}

Path ell() { return Path({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}); }

// The robot at the origin, the box at (2, 2), perfect sensing at 30 Hz.
class RobotTravel : public ::testing::Test {
 protected:
  sim::World world{sim::WorldParams{}, box(), nullptr, {0.0, 0.0, 0.0}, {2.0, 2.0, 0.0}, 1};
  std::unique_ptr<robot_io::Driver> driver = worldDriver(world);
  robot_io::SafetyLayer safety{*driver, robot_io::SafetyParams{}};
  SimStateSource source{world, 1.0 / 30.0, sim::makePerfectSensing()};
  TickState st;
};

}  // namespace

TEST_F(RobotTravel, FollowsThePathToItsEndFacingTheObjectAndStops) {
  TravelParams p;
  p.speed = 0.3;
  const TravelResult r = travelAlong(source, safety, ell(), Vec2(2.0, 2.0), p, st);
  EXPECT_TRUE(r.arrived) << r.reason;
  EXPECT_FALSE(safety.stopped());  // halted, not latched: the push goes on with this layer
  EXPECT_LT((world.robotPose().position() - Vec2(1.0, 1.0)).norm(), 0.1);
  EXPECT_LT(r.time_s, 2.0 * 2.0 / p.speed);  // 2 m at 0.3 m/s, with its ramps
  EXPECT_GT(r.time_s, 2.0 / p.speed * 0.8);
  EXPECT_NEAR(std::atan2(1.0, 1.0), world.robotPose().yaw, 0.3);  // facing (2, 2)
  world.step(0.5);
  EXPECT_LT(std::hypot(world.robotVelocity().vx, world.robotVelocity().vy), 0.02);
}

TEST_F(RobotTravel, TheOperatorsStopEndsItAtOnce) {
  TravelParams p;
  int ticks = 0;
  p.stop_requested = [&ticks] { return ++ticks > 30; };  // after one second
  const TravelResult r = travelAlong(source, safety, ell(), Vec2(2.0, 2.0), p, st);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.arrived);
  EXPECT_TRUE(safety.stopped());
  EXPECT_LT(r.time_s, 1.1);
  EXPECT_LT(world.robotPose().x, 0.3);
}
