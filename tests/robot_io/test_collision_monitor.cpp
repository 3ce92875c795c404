// The collision monitor's pure functions, each alone, then combined: the
// stop zone, the slowdown ramp, a mover's believed position by age, the
// swept-area contact, the corridor ahead, the distance sensors, and the
// parameters' declared ranges and their table in docs/formats.md.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "robot_io/collision_monitor.hpp"
#include "robot_io/collision_monitor_params.hpp"

using namespace cp::robot_io;
using cp::Corridor;
using cp::MovingObstacle;
using cp::Path;
using cp::Pose2;
using cp::Twist2;
using cp::Vec2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

MovingObstacle mover(Vec2 p, Vec2 v = Vec2::Zero(), double r = 0.25, int id = 7, double stamp = 0.0) {
  MovingObstacle m;
  m.id = id;
  m.position = p;
  m.velocity = v;
  m.radius = r;
  m.stamp = stamp;
  return m;
}

/// A straight 1 m wide corridor along x from 0 to 10.
Corridor straightCorridor() { return Corridor(Path({Vec2(0, 0), Vec2(10, 0)}), 1.0, 0.23, 0.2); }

/// The robot at x = 0.5 behind the object at x = 1, pushing along +x at 0.15 m/s.
MonitorInput pushing(const cp::MoverPicture& pic, const Corridor* corridor) {
  MonitorInput in;
  in.now = 0.0;
  in.robot = Pose2{0.5, 0.0, 0.0};
  in.robot_radius = 0.23;
  in.cmd = Twist2{0.15, 0.0, 0.0};
  in.current_speed = 0.15;
  in.object_known = true;
  in.object = Vec2(1.0, 0.0);
  in.object_radius = 0.2;
  in.corridor = corridor;
  in.movers = &pic;
  return in;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

TEST(CollisionMonitor, StopDistanceIsBrakingPlusLatencyPlusMargin) {
  CollisionMonitorParams p;
  p.deceleration = 0.8, p.latency = 0.15, p.stop_margin = 0.15;
  EXPECT_DOUBLE_EQ(stopDistance(0.0, p), 0.15);
  EXPECT_NEAR(stopDistance(0.3, p), 0.09 / 1.6 + 0.045 + 0.15, 1e-12);
  EXPECT_GT(stopDistance(0.3, p), stopDistance(0.15, p));
}

TEST(CollisionMonitor, SlowdownScaleIsZeroInTheStopZoneAndRisesLinearly) {
  EXPECT_EQ(slowdownScale(0.2, 0.3, 0.5), 0.0);
  EXPECT_EQ(slowdownScale(0.3, 0.3, 0.5), 0.0);
  EXPECT_NEAR(slowdownScale(0.55, 0.3, 0.5), 0.5, 1e-12);
  EXPECT_EQ(slowdownScale(0.9, 0.3, 0.5), 1.0);
  EXPECT_EQ(slowdownScale(kInf, 0.3, 0.5), 1.0);
  EXPECT_EQ(slowdownScale(std::nan(""), 0.3, 0.5), 0.0);
  EXPECT_EQ(slowdownScale(0.31, 0.3, 0.0), 1.0);  // no slowdown zone: a hard edge
}

TEST(CollisionMonitor, FreshMoverIsPredictedHeldWhenUnseenThenDropped) {
  CollisionMonitorParams p;
  p.mover_timeout = 0.5, p.mover_hold = 2.0;
  const MovingObstacle m = mover({1, 1}, {1, 0}, 0.25, 3, 10.0);
  const auto fresh = moverAt(m, 10.4, p);
  ASSERT_TRUE(fresh);
  EXPECT_NEAR(fresh->position.x(), 1.4, 1e-12);
  EXPECT_NEAR(fresh->velocity.x(), 1.0, 1e-12);
  const auto held = moverAt(m, 11.5, p);
  ASSERT_TRUE(held);
  EXPECT_NEAR(held->position.x(), 1.0, 1e-12);  // where it was last seen, standing
  EXPECT_EQ(held->velocity.norm(), 0.0);
  EXPECT_FALSE(moverAt(m, 12.6, p));
  EXPECT_FALSE(moverAt(mover({1, 1}, {0, 0}, 0.25, 3, -1.0), 0.0, p));  // never measured
}

TEST(CollisionMonitor, TravelToContactOfAStandingMoverAhead) {
  const double travel = travelToContact({0, 0}, 0.23, {0.5, 0}, mover({2, 0}), 0.0, 10.0);
  EXPECT_NEAR(travel, 2.0 - 0.48, 1e-9);
  // The margin is reached earlier.
  EXPECT_NEAR(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({2, 0}), 0.1, 10.0), 2.0 - 0.58, 1e-9);
}

TEST(CollisionMonitor, TravelToContactIgnoresMoversBesideBehindOrBeyondTheHorizon) {
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({2, 1.0}), 0.0, 10.0), kInf);   // beside
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({-2, 0}), 0.0, 10.0), kInf);    // behind
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({2, 0}), 0.0, 2.0), kInf);      // 3 s away
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {0.0, 0}, mover({2, 0}), 0.0, 10.0), kInf);     // both at rest
}

TEST(CollisionMonitor, TravelToContactPredictsMoversAtTheirVelocity) {
  // Walking towards the robot at 1 m/s: they meet after 1.52 / 1.5 s.
  EXPECT_NEAR(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({2, 0}, {-1, 0}), 0.0, 10.0), 0.5 * 1.52 / 1.5, 1e-9);
  // Crossing 2 m ahead at 1 m/s from 1.5 m to the side: it passes long
  // before the robot (0.5 m/s) gets there (1.1 m apart at the closest).
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({2.0, 1.5}, {0, -1.0}), 0.0, 10.0), kInf);
  // The same person crossing right in front: they meet.
  EXPECT_LT(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({0.6, 1.5}, {0, -1.0}), 0.0, 10.0), kInf);
}

TEST(CollisionMonitor, TravelToContactWhenAlreadyTouching) {
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {0.5, 0}, mover({0.4, 0}), 0.0, 10.0), 0.0);   // driving into it
  EXPECT_EQ(travelToContact({0, 0}, 0.23, {-0.5, 0}, mover({0.4, 0}), 0.0, 10.0), kInf);  // backing off
}

TEST(CollisionMonitor, CorridorAheadOfTheObject) {
  const Corridor c = straightCorridor();
  const Vec2 object(1.0, 0.0);
  // Standing on the path 1.5 m ahead: 1.5 - 0.2 - 0.25 of arc to contact.
  EXPECT_NEAR(corridorTravelToMover(c, object, 0.2, mover({2.5, 0}), 1.5, 2.0, 0.0), 1.05, 1e-9);
  // Inside the corridor but off the path still counts (the corridor is the push's room).
  EXPECT_NEAR(corridorTravelToMover(c, object, 0.2, mover({2.5, 0.6}), 1.5, 2.0, 0.0), 1.05, 1e-9);
  EXPECT_EQ(corridorTravelToMover(c, object, 0.2, mover({2.5, 0.8}), 1.5, 2.0, 0.0), kInf);   // outside
  EXPECT_EQ(corridorTravelToMover(c, object, 0.2, mover({0.2, 0}), 1.5, 2.0, 0.0), kInf);     // behind
  EXPECT_EQ(corridorTravelToMover(c, object, 0.2, mover({4.0, 0}), 1.5, 2.0, 0.0), kInf);     // beyond
  // Walking into the corridor from the side at 1 m/s: inside within the horizon.
  EXPECT_NEAR(corridorTravelToMover(c, object, 0.2, mover({2.0, 1.5}, {0, -1}), 1.5, 2.0, 0.0), 0.55, 1e-9);
  EXPECT_EQ(corridorTravelToMover(c, object, 0.2, mover({2.0, 1.5}, {0, -1}), 1.5, 0.3, 0.0), kInf);
}

TEST(CollisionMonitor, DistanceSensorAheadStopsButNotBehindNorTheObject) {
  CollisionMonitorParams p;
  cp::MoverPicture pic;
  pic.ranges_stamp = 0.0;
  pic.ranges.push_back({cp::deg2rad(40), 0.05, 0.3});   // front left, something close
  pic.ranges.push_back({cp::deg2rad(180), 0.02, 0.3});  // behind
  MonitorInput in = pushing(pic, nullptr);
  in.object_known = false;
  const auto hit = rangeStop(in, p);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->bearing, cp::deg2rad(40), 1e-12);
  EXPECT_NEAR(hit->distance, 0.05, 1e-12);
  in.cmd = Twist2{-0.15, 0, 0};  // backing off: only the one behind counts
  ASSERT_TRUE(rangeStop(in, p));
  EXPECT_NEAR(rangeStop(in, p)->distance, 0.02, 1e-12);
  in.cmd = Twist2{0, 0, 0.5};  // turning on the spot
  EXPECT_FALSE(rangeStop(in, p));
  in.cmd = Twist2{0.15, 0, 0};
  in.now = 1.0;  // stale readings
  EXPECT_FALSE(rangeStop(in, p));
  // A reading that ends on the object's disc is the object being pushed.
  cp::MoverPicture ahead;
  ahead.ranges_stamp = 0.0;
  ahead.ranges.push_back({0.0, 0.03, 0.3});
  MonitorInput push = pushing(ahead, nullptr);
  push.object = Vec2(0.5 + 0.23 + 0.03 + 0.2, 0.0);
  EXPECT_FALSE(rangeStop(push, p));
  push.object_known = false;
  EXPECT_TRUE(rangeStop(push, p));
}

TEST(CollisionMonitor, SweptTravelToAPointAheadBesideAndBehind) {
  const double r = 0.23;
  const Vec2 fwd(0.15, 0.0);
  // Dead ahead, 5 cm beyond the disc's front: 5 cm of travel.
  EXPECT_NEAR(sweptTravelToPoint({r + 0.05, 0.0}, fwd, r, 0.08), 0.05, 1e-12);
  // 0.1 m aside, 0.25 m ahead: the disc's front meets it after 0.25 - sqrt(r^2 - 0.1^2).
  EXPECT_NEAR(sweptTravelToPoint({0.25, 0.1}, fwd, r, 0.08), 0.25 - std::sqrt(r * r - 0.01), 1e-12);
  // Beside the swept band (a wall 1 cm off, passed parallel), behind, too far, standing still.
  EXPECT_EQ(sweptTravelToPoint({0.05, r + 0.01}, fwd, r, 0.08), kInf);
  EXPECT_EQ(sweptTravelToPoint({-0.3, 0.0}, fwd, r, 0.08), kInf);
  EXPECT_EQ(sweptTravelToPoint({r + 0.2, 0.0}, fwd, r, 0.08), kInf);
  EXPECT_EQ(sweptTravelToPoint({r + 0.05, 0.0}, Vec2::Zero(), r, 0.08), kInf);
}

TEST(CollisionMonitor, AWallPassedParallelDoesNotStopButOneAheadDoes) {
  CollisionMonitorParams p;
  // The robot drives along +x with a wall 3 cm off its left side: the
  // sensor at 60 deg (inside the cone) reads it (r + 0.03 - r sin 60) /
  // sin 60 = 7 cm from the disc's rim along its ray.
  const double r = 0.23, s60 = std::sin(cp::deg2rad(60));
  cp::MoverPicture pic;
  pic.ranges_stamp = 0.0;
  pic.ranges.push_back({cp::deg2rad(60), (r + 0.03 - r * s60) / s60, 0.3});
  MonitorInput in = pushing(pic, nullptr);
  in.object_known = false;
  ASSERT_LT(pic.ranges[0].distance, p.range_stop_distance);  // the old rule stopped here
  EXPECT_FALSE(rangeStop(in, p));
  // Heading 45 deg towards the wall: the disc's front reaches that point after 7.4 cm.
  in.cmd = Twist2{0.15 * std::cos(cp::deg2rad(45)), 0.15 * std::sin(cp::deg2rad(45)), 0};
  EXPECT_TRUE(rangeStop(in, p));
}

TEST(CollisionMonitor, VerdictsStopSlowdownClear) {
  CollisionMonitorParams p;
  const Corridor c = straightCorridor();
  cp::MoverPicture pic;
  // A person 0.25 m in front of the object: inside the stop zone.
  pic.movers = {mover({1.0 + 0.2 + 0.25 + 0.1, 0.0})};
  MonitorResult r = checkCollision(pushing(pic, &c), p);
  EXPECT_EQ(r.verdict, MonitorVerdict::Stop);
  EXPECT_EQ(r.scale, 0.0);
  EXPECT_EQ(r.mover_id, 7);
  EXPECT_NEAR(r.clearance, 0.1, 1e-9);
  EXPECT_FALSE(r.reason.empty());
  // 0.6 m of travel left: slowing down.
  pic.movers = {mover({1.0 + 0.2 + 0.25 + 0.6, 0.0})};
  r = checkCollision(pushing(pic, &c), p);
  EXPECT_EQ(r.verdict, MonitorVerdict::Slowdown);
  EXPECT_NEAR(r.scale, (0.6 - r.stop_distance) / p.slowdown_distance, 1e-9);
  EXPECT_GT(r.scale, p.min_scale);
  EXPECT_LT(r.scale, 1.0);
  // Far ahead, beside the corridor, or gone for good: clear.
  for (const MovingObstacle& m : {mover({5.0, 0.0}), mover({2.0, 1.2}), mover({1.8, 0.0}, {0, 0}, 0.25, 7, -10.0)}) {
    pic.movers = {m};
    r = checkCollision(pushing(pic, &c), p);
    EXPECT_EQ(r.verdict, MonitorVerdict::Clear) << m.position.transpose();
    EXPECT_EQ(r.scale, 1.0);
  }
  // Disabled: clear whatever it sees.
  pic.movers = {mover({1.5, 0.0})};
  p.enabled = false;
  EXPECT_EQ(checkCollision(pushing(pic, &c), p).verdict, MonitorVerdict::Clear);
}

TEST(CollisionMonitor, ASlowdownBelowTheMinimumScaleStops) {
  CollisionMonitorParams p;
  const Corridor c = straightCorridor();
  cp::MoverPicture pic;
  MonitorInput in = pushing(pic, &c);
  const double d_stop = stopDistance(0.15, p);
  pic.movers = {mover({1.0 + 0.2 + 0.25 + d_stop + 0.5 * p.min_scale * p.slowdown_distance, 0.0})};
  EXPECT_EQ(checkCollision(in, p).verdict, MonitorVerdict::Stop);
  p.min_scale = 0.0;
  EXPECT_EQ(checkCollision(in, p).verdict, MonitorVerdict::Slowdown);
}

TEST(CollisionMonitor, TheStopZoneGrowsWithSpeed) {
  CollisionMonitorParams p;
  cp::MoverPicture pic;
  MonitorInput in = pushing(pic, nullptr);
  in.object_known = false;
  // 0.5 m of travel to a person straight ahead of the robot.
  pic.movers = {mover({0.5 + 0.23 + 0.25 + 0.5, 0.0})};
  in.cmd = Twist2{0.1, 0, 0}, in.current_speed = 0.1;
  EXPECT_NE(checkCollision(in, p).verdict, MonitorVerdict::Stop);
  in.cmd = Twist2{0.9, 0, 0}, in.current_speed = 0.9;  // v^2 / 2a alone is 0.51 m at 0.8 m/s^2
  EXPECT_EQ(checkCollision(in, p).verdict, MonitorVerdict::Stop);
}

TEST(CollisionMonitor, TheObjectsSweptAreaCountsOnlyWhileDrivingTowardsIt) {
  CollisionMonitorParams p;
  cp::MoverPicture pic;
  // In the object's way (0.3 m in front of it) but not in the robot's own way's reach.
  pic.movers = {mover({1.0 + 0.2 + 0.25 + 0.15, 0.0})};
  MonitorInput in = pushing(pic, nullptr);
  EXPECT_EQ(checkCollision(in, p).verdict, MonitorVerdict::Stop);
  in.cmd = Twist2{0.0, 0.15, 0.0};  // relocating sideways, away from the object's line
  EXPECT_EQ(checkCollision(in, p).verdict, MonitorVerdict::Clear);
}

TEST(CollisionMonitor, ApplyScalesOrZeros) {
  MonitorResult r;
  r.verdict = MonitorVerdict::Slowdown, r.scale = 0.5;
  const Twist2 half = applyMonitor({0.2, -0.1, 0.4}, r);
  EXPECT_DOUBLE_EQ(half.vx, 0.1);
  EXPECT_DOUBLE_EQ(half.vy, -0.05);
  EXPECT_DOUBLE_EQ(half.wz, 0.2);
  r.verdict = MonitorVerdict::Stop, r.scale = 0.0;
  EXPECT_TRUE(applyMonitor({0.2, -0.1, 0.4}, r).isZero());
}

TEST(CollisionMonitorParams, DefaultsAndEveryDeclaredBoundEnforced) {
  const CollisionMonitorParams defaults = loadCollisionMonitorParams(cp::YamlReader(YAML::Load("{}"), "scene.yaml"));
  EXPECT_EQ(defaults.stuck_timeout, CollisionMonitorParams{}.stuck_timeout);
  EXPECT_TRUE(defaults.enabled);
  for (const MonitorParamDecl& d : monitorParamDecls()) {
    const auto* number = std::get_if<double CollisionMonitorParams::*>(&d.member);
    if (!number) continue;
    for (double bad : {d.lo - 1.0, d.hi * 2.0 + 1.0}) {
      YAML::Node n;
      n[d.key] = bad;
      try {
        loadCollisionMonitorParams(cp::YamlReader(n, "scene.yaml", "collision_monitor"));
        ADD_FAILURE() << d.key << " = " << bad << " was accepted";
      } catch (const cp::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("collision_monitor.") + d.key), std::string::npos) << e.what();
      }
    }
    YAML::Node ok;
    ok[d.key] = 0.5 * (d.lo + d.hi);
    EXPECT_DOUBLE_EQ(loadCollisionMonitorParams(cp::YamlReader(ok, "scene.yaml")).**number, 0.5 * (d.lo + d.hi));
  }
  YAML::Node off;
  off["enabled"] = false;
  EXPECT_FALSE(loadCollisionMonitorParams(cp::YamlReader(off, "scene.yaml")).enabled);
}

TEST(CollisionMonitorParams, FormatsTableIsTheDeclarations) {
  const std::string path = std::string(CP_SOURCE_DIR) + "/docs/formats.md";
  const std::string formats = readFile(path);
  const std::string begin = "<!-- collision monitor parameters: generated by monitorParamsMarkdownTable -->\n";
  const std::size_t b = formats.find(begin);
  ASSERT_NE(b, std::string::npos) << path << " has no line " << begin;
  const std::size_t from = b + begin.size();
  const std::size_t e = formats.find("<!-- end of collision monitor parameters -->", from);
  ASSERT_NE(e, std::string::npos);
  const std::string expected = monitorParamsMarkdownTable();
  if (formats.substr(from, e - from) != expected) {
    const std::string out = std::string(CP_BINARY_DIR) + "/monitor_params_table.md";
    std::ofstream(out) << expected;
    ADD_FAILURE() << path << ": the collision monitor's table differs from the declarations; the generated table is in "
                  << out;
  }
}
