// People and a second robot in the simulated world: they walk their routes
// at each leg's speed and pause, block the robot physically, and a person
// stops for a robot standing still but not for a moving one.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

const ObjectSpec& cylinder() { return cp::test::defaultObject("small_cylinder"); }

// The object far away, so only the robot and the mover meet.
World openFloor(const Pose2& robot = Pose2{0, 0, 0}) {
  return World(WorldParams{}, cylinder(), nullptr, robot, Pose2{10, 10, 0}, 1);
}

MoverSpec walker(const Vec2& start, std::vector<MoverWaypoint> route, MoverKind kind = MoverKind::Person) {
  MoverSpec m;
  m.kind = kind;
  m.radius = 0.25;
  m.start = start;
  m.route = std::move(route);
  return m;
}

}  // namespace

TEST(WorldMovers, FollowsItsRouteAtEachLegsSpeedWithDelayAndPause) {
  World w = openFloor();
  MoverSpec m = walker({3, 0}, {{Vec2(3, 2), 0.5, 1.0}, {Vec2(5, 2), 1.0, 0.0}});
  m.start_delay_s = 0.5;
  ASSERT_EQ(w.addMover(m), 0);
  w.step(0.5);  // the start delay
  EXPECT_NEAR(w.movers()[0].position.y(), 0.0, 1e-6);
  w.step(2.0);  // 2 s at 0.5 m/s: at (3, 1)
  EXPECT_NEAR(w.movers()[0].position.x(), 3.0, 1e-4);
  EXPECT_NEAR(w.movers()[0].position.y(), 1.0, 5e-3);
  EXPECT_NEAR(w.movers()[0].velocity.y(), 0.5, 1e-4);
  EXPECT_NEAR(w.movers()[0].heading, kPi / 2, 1e-6);
  w.step(2.2);  // arrives at 4.5 s, pauses 1 s
  EXPECT_NEAR(w.movers()[0].position.y(), 2.0, 1e-4);
  EXPECT_NEAR(w.movers()[0].velocity.norm(), 0.0, 1e-9);
  w.step(1.0);  // 5.7 s: 0.2 s into the second leg at 1 m/s
  EXPECT_NEAR(w.movers()[0].position.x(), 3.2, 6e-3);
  EXPECT_NEAR(w.movers()[0].velocity.x(), 1.0, 1e-4);
  w.step(3.0);  // the route is done: it stands at its last waypoint
  EXPECT_NEAR(w.movers()[0].position.x(), 5.0, 1e-4);
  EXPECT_NEAR(w.movers()[0].velocity.norm(), 0.0, 1e-9);
}

TEST(WorldMovers, ALoopingRouteIsWalkedAgain) {
  World w = openFloor();
  MoverSpec m = walker({3, 0}, {{Vec2(4, 0), 1.0, 0.0}, {Vec2(3, 0), 1.0, 0.0}});
  m.loop = true;
  w.addMover(m);
  w.step(2.5);  // out and back, then half way out again
  EXPECT_NEAR(w.movers()[0].position.x(), 3.5, 6e-3);
  EXPECT_GT(w.movers()[0].velocity.x(), 0.9);
}

TEST(WorldMovers, BlocksTheRobotDrivenAtIt) {
  World w = openFloor();
  w.addMover(walker({1.5, 0}, {}, MoverKind::Robot));  // a second robot standing
  w.setCommand({0.4, 0, 0});
  w.step(6.0);
  // Stopped at the mover's surface: 1.5 - 0.25 - 0.23.
  EXPECT_NEAR(w.robotPose().x, 1.02, 0.01);
  EXPECT_NEAR(w.movers()[0].position.x(), 1.5, 1e-6) << "a kinematic mover is not pushed";
  EXPECT_TRUE(w.bumperPressed());
  EXPECT_TRUE(w.bumper());
}

TEST(WorldMovers, APersonStopsForARobotAtRest) {
  World w = openFloor();
  w.addMover(walker({3, 0}, {{Vec2(-3, 0), 1.0, 0.0}}));
  w.step(4.0);  // at the margin from 2.4 s on, standing out its patience (2 s)
  const MoverState s = w.movers()[0];
  const double gap = s.position.x() - 0.23 - 0.25;
  // It stands at the margin, within one 5 ms substep at 1 m/s of it.
  EXPECT_GE(gap, WorldParams{}.person_yield_margin - 1e-6);
  EXPECT_LE(gap, WorldParams{}.person_yield_margin + 0.0051);
  EXPECT_NEAR(s.velocity.norm(), 0.0, 1e-9);
  EXPECT_FALSE(w.bumperPressed());
  EXPECT_NEAR(w.robotPose().x, 0.0, 1e-6);
  // The robot moves aside: the person walks on.
  w.setCommand({0, 0.5, 0});
  w.step(4.0);
  EXPECT_LT(w.movers()[0].position.x(), -2.0);
}

TEST(WorldMovers, APersonWalksAroundARobotThatKeepsStandingWithoutTouchingIt) {
  World w = openFloor();
  w.addMover(walker({3, 0}, {{Vec2(-3, 0), 1.0, 0.0}}));
  double closest = 1e9;
  for (int k = 0; k < 500; ++k) {  // 10 s
    w.step(0.02);
    closest = std::min(closest, (w.movers()[0].position - Vec2(0, 0)).norm() - 0.23 - 0.25);
    ASSERT_FALSE(w.bumperPressed()) << "touched at " << w.time() << " s";
  }
  EXPECT_GE(closest, WorldParams{}.person_yield_margin - 0.01);
  EXPECT_NEAR(w.movers()[0].position.x(), -3.0, 1e-3) << "arrived past the robot";
  EXPECT_NEAR(w.robotPose().x, 0.0, 1e-6);
}

TEST(WorldMovers, APersonDoesNotStopForAMovingRobot) {
  World w = openFloor();
  w.addMover(walker({3, 0}, {{Vec2(-3, 0), 0.5, 0.0}}));
  w.setCommand({0.3, 0, 0});
  bool touched = false;
  for (int k = 0; k < 200 && !touched; ++k) {
    w.step(0.02);
    touched = w.bumperPressed();
  }
  EXPECT_TRUE(touched) << "the person walked on into the moving robot";
}

TEST(WorldMovers, APersonStopsForAnObjectAtRest) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{-5, 0, 0}, Pose2{0, 0, 0}, 1);
  w.addMover(walker({2, 0}, {{Vec2(-2, 0), 1.0, 0.0}}));
  w.step(3.0);  // at the margin from 1.6 s on, within its patience
  EXPECT_GT(w.movers()[0].position.x(), 0.06 + 0.25 + WorldParams{}.person_yield_margin - 1e-6);
  w.step(5.0);  // then around it
  EXPECT_NEAR(w.movers()[0].position.x(), -2.0, 1e-3);
  EXPECT_NEAR(w.objectPose().x, 0.0, 1e-6) << "the object was not shoved";
  EXPECT_NEAR(w.objectPose().y, 0.0, 1e-6);
}

TEST(WorldMovers, SameMoversSameRunIsBitIdentical) {
  auto run = [] {
    World w = openFloor();
    MoverSpec m = walker({2, 1}, {{Vec2(0.3, 0.1), 0.8, 0.3}, {Vec2(2, -1), 1.2, 0.0}});
    m.loop = true;
    w.addMover(m);
    for (int k = 0; k < 300; ++k) {
      w.setCommand({0.2 * std::sin(0.05 * k), 0.1, 0.0});
      w.step(0.03);
    }
    return std::vector<double>{w.robotPose().x, w.robotPose().y, w.movers()[0].position.x(),
                               w.movers()[0].position.y()};
  };
  EXPECT_EQ(run(), run());
}

TEST(WorldMovers, BadMoversAreInputErrors) {
  World w = openFloor();
  EXPECT_THROW(w.addMover(walker({0.3, 0}, {})), InputError);  // on the robot
  EXPECT_THROW(w.addMover(walker({10, 10.1}, {})), InputError);  // on the object
  EXPECT_THROW(w.addMover(walker({3, 0}, {{Vec2(4, 0), 0.0, 0.0}})), InputError);
  MoverSpec m = walker({3, 0}, {});
  m.radius = -0.1;
  EXPECT_THROW(w.addMover(m), InputError);
  EXPECT_TRUE(w.movers().empty());
}

TEST(WorldRanges, ASensorSeesAMoverAtItsDistance) {
  World w = openFloor(Pose2{0, 0, 0.3});
  // Sensor 2 looks 80 deg from the front: the mover's surface 0.15 m from the rim along it.
  const double a = 0.3 + 2 * 40.0 * kPi / 180.0;
  const double centre = 0.23 + 0.15 + 0.25;
  w.addMover(walker({centre * std::cos(a), centre * std::sin(a)}, {}));
  const std::vector<RangeReading> r = w.rangeReadings();
  ASSERT_EQ(r.size(), 9u);
  EXPECT_NEAR(r[2].bearing, 80.0 * kPi / 180.0, 1e-9);
  EXPECT_NEAR(r[2].distance, 0.15, 2e-3);
  EXPECT_DOUBLE_EQ(r[0].distance, r[0].max_range);
  EXPECT_DOUBLE_EQ(r[5].distance, 0.30);
}

TEST(WorldRanges, NothingBeyondTheRangeAndWallsAndTheObjectAreSeen) {
  const std::vector<RangeReading> far = [] {
    World w = openFloor();
    w.addMover(walker({0.23 + 0.31 + 0.25, 0}, {}));  // 1 cm beyond the range
    return w.rangeReadings();
  }();
  for (const RangeReading& r : far) EXPECT_DOUBLE_EQ(r.distance, 0.30);
  // The object 0.1 m in front of the robot's rim (cylinder r = 0.06).
  World w(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{0.23 + 0.1 + 0.06, 0, 0}, 1);
  EXPECT_NEAR(w.rangeReadings()[0].distance, 0.10, 2e-3);
}

TEST(WorldRanges, NoiseIsSeededAndOnlyWhereSomethingIsSeen) {
  WorldParams p;
  p.distance_sensor_noise = 0.01;
  auto read = [&](std::uint64_t seed) {
    World w(p, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{0.23 + 0.1 + 0.06, 0, 0}, seed);
    return w.rangeReadings();
  };
  const auto a = read(3), b = read(3), c = read(4);
  EXPECT_EQ(a[0].distance, b[0].distance);
  EXPECT_NE(a[0].distance, c[0].distance);
  EXPECT_NEAR(a[0].distance, 0.10, 0.05);
  EXPECT_DOUBLE_EQ(a[4].distance, 0.30);
}

TEST(WorldBumper, PushingTheObjectIsNotABumperHit) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{0.35, 0, 0}, 1);
  w.setCommand({0.2, 0, 0});
  w.step(2.0);
  ASSERT_TRUE(w.robotObjectContact());
  EXPECT_FALSE(w.bumperPressed());
}

TEST(WorldMovers, ACopyOfARunningWorldsMoversFollowsThem) {
  World w = openFloor();
  MoverSpec m = walker({2, 1}, {{Vec2(2, -1), 0.8, 0.7}, {Vec2(3, 0), 1.1, 0.0}});
  m.loop = true;
  m.start_delay_s = 0.3;
  w.addMover(m);
  w.step(2.1);  // into its pause at (2, -1)
  World copy = openFloor();
  copy.addMoversOf(w);
  ASSERT_EQ(copy.movers().size(), 1u);
  for (int k = 0; k < 60; ++k) {
    w.step(0.05);
    copy.step(0.05);
  }
  EXPECT_NEAR((copy.movers()[0].position - w.movers()[0].position).norm(), 0.0, 1e-4);
  EXPECT_GT((w.movers()[0].position - Vec2(2, -1)).norm(), 0.5) << "it walked on after its pause";
  World fresh = openFloor();
  fresh.addMover(m);  // the same spec from the start is elsewhere now
  fresh.step(3.0);
  EXPECT_GT((fresh.movers()[0].position - w.movers()[0].position).norm(), 0.1);
}
