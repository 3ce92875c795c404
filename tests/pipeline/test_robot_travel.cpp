// The robot's way across a room between two pushes: along the path to its
// end, facing the object, halted there; the operator's stop ends it at once;
// round a wall's end it keeps the room the path was planned with.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "core/angles.hpp"
#include "pipeline/robot_travel.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "planning/clearance_field.hpp"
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

// Records where the robot stands on every tick of another source.
class TrackingSource : public StateSource {
 public:
  explicit TrackingSource(StateSource& inner) : inner_(inner) {}
  bool next(TickState& out) override {
    if (!inner_.next(out)) return false;
    track.push_back(out.robot.position());
    return true;
  }
  std::vector<Vec2> track;

 private:
  StateSource& inner_;
};

// A 4 x 4 m grid (2 cm cells) with a wall 0.2 m thick along x = 0.9..1.1
// from the bottom edge up to y = 1.
OccupancyGrid wallWithAnEnd() {
  OccupancyGrid g;
  g.resolution = 0.02;
  g.width = g.height = 200;
  g.origin = Pose2{-1.0, -1.0, 0.0};
  g.cells.assign(static_cast<std::size_t>(g.width * g.height), 0);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Vec2 c = g.cellCentre(cx, cy);
      if (c.x() > 0.9 && c.x() < 1.1 && c.y() < 1.0) g.cells[static_cast<std::size_t>(cy * g.width + cx)] = 1;
    }
  return g;
}

// The U round that wall's end, 5 cm off it for the robot's 0.23 m disc (as
// the room's travel is planned): up at x = 0.62, round both corners on
// arcs of 0.28 m (a waypoint every 15 degrees), down at x = 1.38.
Path uRoundTheEnd() {
  std::vector<Vec2> pts{{0.62, 0.0}};
  for (int k = 0; k <= 6; ++k) {
    const double a = kPi - k * kPi / 12.0;
    pts.emplace_back(0.9 + 0.28 * std::cos(a), 1.0 + 0.28 * std::sin(a));
  }
  for (int k = 0; k <= 6; ++k) {
    const double a = kPi / 2.0 - k * kPi / 12.0;
    pts.emplace_back(1.1 + 0.28 * std::cos(a), 1.0 + 0.28 * std::sin(a));
  }
  pts.emplace_back(1.38, 0.0);
  return Path(pts);
}

// Travels the U with or without the map's clearance; the robot's smallest
// clearance to the wall over the travel (metres past its disc).
double closestApproach(bool with_room, bool& arrived) {
  const OccupancyGrid map = wallWithAnEnd();
  const planning::ClearanceField field(map);
  sim::World world{sim::WorldParams{}, box(), nullptr, {0.62, 0.0, 0.0}, {2.5, -0.5, 0.0}, 1};
  std::unique_ptr<robot_io::Driver> driver = worldDriver(world);
  robot_io::SafetyLayer safety{*driver, robot_io::SafetyParams{}};
  SimStateSource sim_source{world, 1.0 / 30.0, sim::makePerfectSensing()};
  TrackingSource source(sim_source);
  TravelParams p;
  if (with_room) p.room = &field;
  TickState st;
  arrived = travelAlong(source, safety, uRoundTheEnd(), Vec2(1.38, -0.5), p, st).arrived;
  double closest = std::numeric_limits<double>::infinity();
  for (const Vec2& at : source.track) closest = std::min(closest, field.clearance(at) - p.radius);
  return closest;
}

}  // namespace

TEST(RobotTravelRoom, RoundAWallsEndItKeepsOffTheCornerThePathWasPlannedRoundOf) {
  bool arrived_room = false, arrived_bare = false;
  const double with_room = closestApproach(true, arrived_room);
  const double bare = closestApproach(false, arrived_bare);
  std::cout << "closest approach past the disc round the wall's end: " << with_room << " m with the map's clearance, "
            << bare << " m steering 0.3 m ahead without it\n";
  EXPECT_TRUE(arrived_room);
  // The path keeps 5 cm; with the clearance the disc never reaches the
  // wall (measured: 1.2 cm left at the closest, the corner's grid cell).
  EXPECT_GT(with_room, 0.005);
  // The premise: steering 0.3 m ahead alone cuts the corner into the wall
  // (measured: 6.4 cm into it; the simulated world here has no walls).
  EXPECT_LT(bare, 0.0);
}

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
