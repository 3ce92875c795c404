#include "pipeline/tidy_drive.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "pipeline/mover_replan.hpp"
#include "pipeline/robot_backout.hpp"
#include "pipeline/robot_travel.hpp"
#include "pipeline/tidy_obstacles.hpp"
#include "planning/clearance_field.hpp"
#include "planning/errors.hpp"
#include "planning/planner.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

namespace {

// The robot's path from `from` to `to`; a robot that the last push left
// closer to an obstacle (or a shoved object) than the planner admits
// first steps straight out to the nearest point it admits (rings of
// 0.1 m up to 0.5 m, 16 bearings each).
Path robotWay(planning::Planner& planner, const Vec2& from, const Vec2& to, double radius) {
  try {
    return planner.plan(from, to, radius).path;
  } catch (const InputError&) {
  }
  for (int ring = 1; ring <= 5; ++ring)
    for (int k = 0; k < 16; ++k) {
      const double a = k * kPi / 8.0;
      const Vec2 out = from + 0.1 * ring * Vec2(std::cos(a), std::sin(a));
      try {
        const Path rest = planner.plan(out, to, radius).path;
        std::vector<Vec2> pts{from};
        pts.insert(pts.end(), rest.points().begin(), rest.points().end());
        return Path(pts);
      } catch (const InputError&) {
      }
    }
  return planner.plan(from, to, radius).path;  // throws the planner's own reason
}

// A robot the last push left wedged (bumper pressed, or closer to an
// obstacle than the planner admits) backs out first (robot_backout.hpp);
// without it every later push of the episode failed at once (box-delivery
// divider seed 3: 1 of 10 delivered, each travel "stopped: bumper").
// False when the operator's stop ended it (latched on `safety`).
bool backOutIfWedged(TidyContext& c, StateSource& source, robot_io::Driver& driver, robot_io::SafetyLayer& safety,
                     const OccupancyGrid& map) {
  const BackoutParams bp = [] {
    BackoutParams p;
    p.stop_requested = [] { return robot_io::StopGuard::stopRequested(); };
    return p;
  }();
  const Vec2 robot = c.world.robotPose().position();
  if (!robotWedged(map, robot, c.scene.robot_radius, 0.5 * bp.clear, driver.bumper())) return true;
  TickState st;
  const BackoutResult b = backOut(source, driver, c.scene.robot.safety, map, c.scene.robot_radius, bp, st);
  ++c.book.result().backouts;
  spdlog::info("tidy: the robot was wedged: backed out {:.2f} m{}", b.moved_m, b.freed ? "" : " (" + b.reason + ")");
  if (b.stopped) {
    safety.stop("operator stop");
    return false;
  }
  if (safety.stopped()) safety.clearStop();
  return true;
}

}  // namespace

std::vector<Vec2> stagingPoints(const Vec2& at, const Vec2& ahead, double r_o, double r_r) {
  const Vec2 u = (ahead - at).normalized();
  std::vector<Vec2> out;
  for (const double gap : {0.15, 0.08, 0.03})
    for (const double turn : {0.0, 0.3, -0.3, 0.6, -0.6}) {
      const Vec2 d(std::cos(turn) * u.x() - std::sin(turn) * u.y(), std::sin(turn) * u.x() + std::cos(turn) * u.y());
      out.push_back(at - (r_o + r_r + gap) * d);
    }
  return out;
}

namespace {

// The robot stands at one of the staging points already (within
// kAtStaging of one where its disc fits): no travel, the push's approach
// starts from there. A robot merely near the object travels too: the last
// push or a back-out leaves it beside the box, often on its far side by a
// wall or the divider's end, and the skill's approach round the box from
// there was held by the collision monitor's range stop until the push's
// timeout (box-delivery divider seed 1: a staging leg "timeout (0.80 m
// from its end)", the robot 3 cm from the divider's corner for 300 s).
constexpr double kAtStaging = 0.3;  // m

bool atStaging(const planning::ClearanceField& field, const Vec2& robot, const std::vector<Vec2>& staging,
               double r_r) {
  for (const Vec2& s : staging)
    if ((robot - s).norm() <= kAtStaging && field.clearance(s) >= r_r) return true;
  return false;
}

// The robot's way to the first staging point it can reach. First on the
// map with the walls, columns and divider grown by kStaticRoom (the objects
// not: the staging point lies 3-15 cm from the box's disc), so the way
// keeps off their corners: round the divider's end a way planned 5 cm off
// it ended "stopped: bumper" 85 times in 25 episodes. Then with
// kTravelMargin round the robot's disc on the room's map, then with its
// bare disc. Throws the last planner's reason when no staging point is
// reachable.
constexpr double kStaticRoom = 0.12;
constexpr double kTravelMargin = 0.05;

Path wayToStaging(const OccupancyGrid& map, const OccupancyGrid& statics, const planning::PlannerParams& params,
                  const Vec2& robot, const std::vector<Vec2>& staging, double r_r) {
  const OccupancyGrid roomy = withStaticGrown(map, statics, kStaticRoom);
  planning::Planner wide(roomy, params);
  for (const Vec2& s : staging) {
    if (wide.clearanceField().clearance(s) < r_r) continue;
    try {
      return robotWay(wide, robot, s, r_r);
    } catch (const std::exception&) {
    }
  }
  planning::Planner planner(map, params);
  for (const double margin : {kTravelMargin, 0.0})
    for (std::size_t k = 0; k < staging.size(); ++k) {
      try {
        return robotWay(planner, robot, staging[k], r_r + margin);
      } catch (const std::exception&) {
        if (margin == 0.0 && k + 1 == staging.size()) throw;
      }
    }
  return {};
}

}  // namespace

void driveToObject(TidyContext& c, StateSource& source, robot_io::Driver& driver, robot_io::SafetyLayer& safety,
                   const OccupancyGrid& blocked, int i, const Vec2& at, const Path& object_path, double speed) {
  const std::string& name = c.room.objects[static_cast<std::size_t>(i)].name;
  const double r_o = c.world.objectRadius(i), r_r = c.scene.robot_radius;
  MovingObstacle self;
  self.position = at;
  self.radius = r_o + 0.02;
  const OccupancyGrid map = withMoverDiscs(blocked, {self}, 0.0);
  if (!backOutIfWedged(c, source, driver, safety, map)) return;
  if (object_path.size() < 2) return;
  Vec2 ahead = object_path.back();
  for (std::size_t k = 1; k < object_path.size(); ++k)
    if (object_path.arcLength(k) >= 0.3) {
      ahead = object_path[k];
      break;
    }
  const std::vector<Vec2> staging = stagingPoints(at, ahead, r_o, r_r);
  const planning::ClearanceField room(map);  // where the robot may stand, and what its travel keeps off
  // A travel that ran into something (the bumper) backs out and goes again, once.
  for (int go = 0; go < 2; ++go) {
    const Vec2 robot = c.world.robotPose().position();
    if (atStaging(room, robot, staging, r_r)) return;
    try {
      const Path way = wayToStaging(map, c.room.map, c.scene.planner, robot, staging, r_r);
      TravelParams tp;
      tp.speed = speed;
      tp.room = &room;
      tp.radius = r_r;
      tp.stop_requested = [] { return robot_io::StopGuard::stopRequested(); };
      TickState st;
      const TravelResult t = travelAlong(source, safety, way, at, tp, st);
      if (!t.arrived) spdlog::info("tidy: the robot's way to {} ended early ({})", name, t.reason);
      if (t.stopped) return;  // the latched stop stays: the session ends at once as stopped
      if (safety.stopped()) safety.clearStop();
      if (t.arrived || !driver.bumper() || !backOutIfWedged(c, source, driver, safety, map)) return;
    } catch (const planning::Unreachable& e) {
      spdlog::info("tidy: no way for the robot to {}: {}", name, e.what());
      return;
    } catch (const InputError& e) {
      spdlog::info("tidy: no way for the robot to {}: {}", name, e.what());
      return;
    }
  }
}

}  // namespace cp::pipeline
