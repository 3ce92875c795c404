// The simulated base: velocity commands in the robot frame with acceleration
// limits, walls from the map, bumper, odometry, and bit-for-bit determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

const ObjectSpec& cylinder() {
  return cp::test::defaultObject("small_cylinder");
}

// A 6 x 4 m room at 5 cm with a 20 cm wall at x in [4.0, 4.2).
OccupancyGrid roomWithWall() {
  OccupancyGrid g;
  g.width = 120;
  g.height = 80;
  g.resolution = 0.05;
  g.origin = Pose2{-1.0, -2.0, 0.0};
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 100; x < 104; ++x) g.cells[static_cast<std::size_t>(y) * g.width + x] = 1;
  return g;
}

}  // namespace

TEST(WorldRobot, FollowsTheCommandInItsOwnFrameWithAccelerationLimits) {
  WorldParams p;
  World w(p, cylinder(), nullptr, Pose2{0, 0, kPi / 2}, Pose2{5, 5, 0}, 1);
  w.setCommand({0.5, 0.0, 0.0});
  w.step(0.1);
  EXPECT_NEAR(w.robotVelocity().vx, p.max_linear_accel * 0.1, 0.02);  // still ramping
  w.step(1.9);
  EXPECT_NEAR(w.robotVelocity().vx, 0.5, 1e-3);
  EXPECT_NEAR(w.robotVelocity().vy, 0.0, 1e-3);
  // Robot-frame +x with yaw 90 deg is world +y.
  EXPECT_NEAR(w.robotPose().x, 0.0, 1e-3);
  EXPECT_GT(w.robotPose().y, 0.6);
  EXPECT_NEAR(w.robotPose().yaw, kPi / 2, 1e-3);
}

TEST(WorldRobot, TurnsAndStrafes) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{5, 5, 0}, 1);
  w.setCommand({0.0, 0.2, 0.5});
  w.step(3.0);
  EXPECT_NEAR(w.robotVelocity().vy, 0.2, 2e-3);
  EXPECT_NEAR(w.robotVelocity().wz, 0.5, 2e-3);
  w.setCommand({});
  w.step(2.0);
  EXPECT_NEAR(w.robotVelocity().vx, 0.0, 1e-4);
  EXPECT_NEAR(w.robotVelocity().wz, 0.0, 1e-4);
}

TEST(WorldRobot, CommandIsClampedAndNanMeansStop) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{5, 5, 0}, 1);
  w.setCommand({10.0, 0.0, 100.0});
  EXPECT_NEAR(w.command().vx, WorldParams{}.max_speed, 1e-12);
  EXPECT_NEAR(w.command().wz, WorldParams{}.max_angular_speed, 1e-12);
  w.setCommand({std::nan(""), 0.0, 0.0});
  EXPECT_TRUE(w.command().isZero());
}

TEST(WorldRobot, WallStopsTheRobotAndPressesTheBumper) {
  const OccupancyGrid map = roomWithWall();  // wall face at world x = 4.0
  World w(WorldParams{}, cylinder(), &map, Pose2{3.0, 0.0, 0.0}, Pose2{0.0, 1.0, 0.0}, 1);
  EXPECT_FALSE(w.bumper());
  w.setCommand({0.3, 0.0, 0.0});
  w.step(6.0);
  EXPECT_TRUE(w.bumper());
  EXPECT_NEAR(w.robotPose().x, 4.0 - 0.23, 0.01);
  EXPECT_LT(w.obstacleFixtureCount(), 10);
}

TEST(WorldRobot, ObjectPushedIntoTheWallTouchesIt) {
  const OccupancyGrid map = roomWithWall();  // wall face at world x = 4.0
  World w(WorldParams{}, cylinder(), &map, Pose2{3.0, 0.0, 0.0}, Pose2{3.5, 0.0, 0.0}, 1);
  EXPECT_FALSE(w.objectObstacleContact());
  w.setCommand({0.2, 0.0, 0.0});
  w.step(6.0);
  EXPECT_TRUE(w.objectObstacleContact());
  EXPECT_NEAR(w.objectCentre().x(), 4.0 - 0.06, 0.01);
  EXPECT_FALSE(w.bumper()) << "the robot is held off the wall by the object";
}

TEST(WorldRobot, MapBorderIsAWall) {
  const OccupancyGrid map = roomWithWall();  // map's left edge at x = -1.0
  World w(WorldParams{}, cylinder(), &map, Pose2{0.0, 0.0, 0.0}, Pose2{0.0, 1.0, 0.0}, 1);
  w.setCommand({-0.3, 0.0, 0.0});
  w.step(6.0);
  EXPECT_TRUE(w.bumper());
  EXPECT_NEAR(w.robotPose().x, -1.0 + 0.23, 0.01);
}

TEST(WorldRobot, OdometryFollowsTheWheelsWithSmallDrift) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{1.0, 2.0, 0.3}, Pose2{5, 5, 0}, 42);
  w.setCommand({0.3, 0.1, 0.2});
  w.step(10.0);
  const auto odo = w.odometry();
  const Pose2 truth = w.robotPose();
  // Odometry starts at zero: compare the motion, expressed in the start frame.
  const Pose2 start{1.0, 2.0, 0.3};
  const Vec2 moved = start.transformToLocal(truth.position());
  const double travelled = moved.norm();
  EXPECT_GT(travelled, 1.0);
  EXPECT_NEAR(odo[0], moved.x(), 0.05 * travelled);
  EXPECT_NEAR(odo[1], moved.y(), 0.05 * travelled);
  EXPECT_NEAR(angleDiff(odo[2], angleDiff(truth.yaw, start.yaw)), 0.0, 0.05);
  EXPECT_NEAR(odo[3], w.robotVelocity().vx, 0.02);
  EXPECT_EQ(odo[6], 2000.0);  // one count per 5 ms substep
  EXPECT_FALSE(odo[0] == moved.x());  // the seeded drift is there
}

TEST(WorldRobot, SameSeedSameCommandsIsBitIdentical) {
  const std::vector<ObjectSpec> set = loadObjectSet(defaultObjectSetPath(CP_SOURCE_DIR));
  const ObjectSpec& o = findObject(set, "l_shape");
  const OccupancyGrid map = roomWithWall();
  auto run = [&](std::uint64_t seed) {
    World w(WorldParams{}, o, &map, Pose2{0.0, 0.0, 0.0}, Pose2{0.5, 0.05, 0.3}, seed);
    for (int k = 0; k < 400; ++k) {
      w.setCommand({0.15 + 0.05 * std::sin(0.05 * k), 0.03 * std::cos(0.11 * k), 0.2 * std::sin(0.07 * k)});
      w.step(0.05);
    }
    const Pose2 r = w.robotPose(), ob = w.objectPose();
    const auto odo = w.odometry();
    return std::vector<double>{r.x, r.y, r.yaw, ob.x, ob.y, ob.yaw, odo[0], odo[1], odo[2]};
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a[6], c[6]);  // odometry drift depends on the seed
  EXPECT_EQ(a[3], c[3]);  // the physics does not
  EXPECT_GT(a[3], 1.0);   // the object was pushed
}

TEST(WorldRobot, WorldsInParallelThreadsMatchTheSerialRun) {
  // eval runs trials on several threads: worlds share no state.
  const std::vector<ObjectSpec> set = loadObjectSet(defaultObjectSetPath(CP_SOURCE_DIR));
  auto run = [&](const std::string& name, double* out) {
    const ObjectSpec& o = findObject(set, name);
    World w(WorldParams{}, o, nullptr, Pose2{-0.5, 0.0, 0.0}, Pose2{0.0, 0.02, 0.1}, 3);
    for (int k = 0; k < 300; ++k) {
      w.setCommand({0.15, 0.02 * std::sin(0.1 * k), 0.1 * std::cos(0.05 * k)});
      w.step(0.05);
    }
    out[0] = w.objectPose().x;
    out[1] = w.objectPose().y;
    out[2] = w.objectPose().yaw;
  };
  double serial_a[3], serial_b[3], par_a[3], par_b[3];
  run("triangle", serial_a);
  run("wheeled_toy", serial_b);
  std::thread ta(run, "triangle", par_a), tb(run, "wheeled_toy", par_b);
  ta.join();
  tb.join();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(serial_a[i], par_a[i]);
    EXPECT_EQ(serial_b[i], par_b[i]);
  }
  EXPECT_GT(serial_a[0], 0.5);
}

TEST(WorldRobot, ManySmallStepsEqualOneBigStep) {
  World a(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{5, 5, 0}, 1);
  World b(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{5, 5, 0}, 1);
  a.setCommand({0.2, 0, 0});
  b.setCommand({0.2, 0, 0});
  for (int i = 0; i < 100; ++i) a.step(0.01);
  b.step(1.0);
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.robotPose().x, b.robotPose().x);
}

TEST(WorldRobot, BadParametersAreInputErrors) {
  WorldParams p;
  p.robot_radius = -1.0;
  EXPECT_THROW(World(p, cylinder(), nullptr, Pose2{}, Pose2{1, 1, 0}, 1), InputError);
  p = WorldParams{};
  p.physics_dt = 0.0;
  EXPECT_THROW(World(p, cylinder(), nullptr, Pose2{}, Pose2{1, 1, 0}, 1), InputError);
  EXPECT_THROW(World(WorldParams{}, cylinder(), nullptr, Pose2{std::nan(""), 0, 0}, Pose2{1, 1, 0}, 1), InputError);
  try {
    World(WorldParams{}, cylinder(), nullptr, Pose2{0.2, 0, 0}, Pose2{0, 0, 0}, 1);
    ADD_FAILURE() << "overlapping start accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(World(WorldParams{}, cylinder(), nullptr, Pose2{0.29, 0, 0}, Pose2{0, 0, 0}, 1));  // touching
  OccupancyGrid broken;
  broken.width = 10;
  broken.height = 10;
  EXPECT_THROW(World(WorldParams{}, cylinder(), &broken, Pose2{}, Pose2{1, 1, 0}, 1), InputError);
}

TEST(WorldRobot, ContactFlagWhenPushing) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{-0.35, 0, 0}, Pose2{0, 0, 0}, 1);
  EXPECT_FALSE(w.robotObjectContact());
  w.setCommand({0.15, 0, 0});
  w.step(2.0);
  EXPECT_TRUE(w.robotObjectContact());
  EXPECT_NEAR(w.objectCentre().x() - w.robotPose().x, 0.23 + 0.06, 0.01);
}
