// A copy of a running world, rebuilt from its poses and velocities (what
// eval's oracle rolls forward): with the robot's velocity and drive
// setpoints given by setRobotVelocity it follows the original closely; a
// copy whose robot starts at rest does not.
#include <gtest/gtest.h>

#include "sim/world.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

ObjectSpec box() {
  ObjectSpec o;
  o.name = "box";
  o.mass = 1.5;
  o.parts = {makeBoxPart(0.30, 0.20)};
  o.friction.coefficient = 0.4;
  finalizeObjectSpec(o, "box");
  return o;
}

/// Where the object is after `seconds` of pushing at 0.15 m/s along +x.
Vec2 pushOn(World& w, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds * 30); ++k) {
    w.setCommand({0.15, 0.0, 0.0});
    w.step(1.0 / 30.0);
  }
  return w.objectCentre();
}

double copyError(bool with_robot_velocity) {
  const ObjectSpec o = box();
  const WorldParams params;
  World original(params, o, nullptr, {-0.45, 0.0, 0.0}, {0.0, 0.0, 0.0}, 7);
  pushOn(original, 3.0);  // pushing: the robot in contact, both moving
  EXPECT_TRUE(original.robotObjectContact());
  const Pose2 robot = original.robotPose();
  // Back out of Box2D's few millimetres of contact overlap, as the oracle does.
  World copy(params, o, nullptr, {robot.x - 0.004, robot.y, robot.yaw}, original.objectPose(), 0);
  if (with_robot_velocity) copy.setRobotVelocity(original.robotVelocity());
  const Twist2 v = original.objectVelocityWorld();
  copy.setObjectVelocity({v.vx, v.vy}, v.wz);
  const Vec2 a = pushOn(original, 1.2);
  const Vec2 b = pushOn(copy, 1.2);
  return (a - b).norm();
}

}  // namespace

TEST(WorldCopy, FollowsTheOriginalWithTheRobotsVelocity) {
  const double with = copyError(true);
  const double without = copyError(false);
  // 1.2 s at 0.15 m/s is 18 cm of push; measured 4.3 mm apart with, 14 mm without.
  EXPECT_LT(with, 0.01) << "with the robot's velocity";
  EXPECT_GT(without, 2.0 * with) << "with " << with << " m, without " << without << " m";
}

TEST(WorldCopy, SetRobotVelocityTreatsNonFiniteAsAStop) {
  World w(WorldParams{}, box(), nullptr, {-0.45, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  w.setRobotVelocity({0.2, 0.0, 0.0});
  EXPECT_NEAR(w.robotVelocity().vx, 0.2, 1e-6);
  w.setRobotVelocity({std::nan(""), 0.0, 0.0});
  EXPECT_NEAR(w.robotVelocity().vx, 0.0, 1e-9);
}
