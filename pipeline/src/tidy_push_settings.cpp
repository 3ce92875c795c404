#include "pipeline/tidy_push_settings.hpp"

#include <algorithm>
#include <limits>

#include "pipeline/scene.hpp"

namespace cp::pipeline {

namespace {

// Distance from `p` to the nearest edge of the receptacle.
double edgeDistance(const Receptacle& r, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.polygon.size(); ++i)
    d = std::min(d, distanceToSegment(p, r.polygon[i], r.polygon[(i + 1) % r.polygon.size()]));
  return d;
}

}  // namespace

TidyPushSettings tidyPushSettings(const TidyContext& c, int i, TidyPushKind kind, const Vec2& at, const Vec2& target,
                                  const Vec2& goal) {
  const Scene& scene = c.scene;
  const TidyObject& obj = c.room.objects[static_cast<std::size_t>(i)];
  TidyPushSettings s;
  SessionParams& sp = s.session;
  sp.goal = target;
  sp.robot_radius = scene.robot_radius;
  sp.object_radius = obj.radius();
  sp.goal_tolerance = scene.goal_tolerance;
  control::SkillParams& skill = s.skill;
  skill = scene.skill;
  if (kind == TidyPushKind::Leg) {
    // A leg's end is a waypoint, not a place: near it is enough.
    sp.goal_tolerance = std::max(sp.goal_tolerance, kLegTolerance);
    skill.goal_tolerance = kSkillStopFraction * sp.goal_tolerance;
  } else if (kind == TidyPushKind::Deliver && !obj.goal && c.room.receptacle->takes_away) {
    // Anywhere well inside the receptacle counts: stop once the object's
    // centre is half-way from the centre to the nearest edge.
    sp.goal_tolerance = std::max(sp.goal_tolerance, 0.5 * edgeDistance(*c.room.receptacle, goal));
    skill.goal_tolerance = kSkillStopFraction * sp.goal_tolerance;
  }
  // The skill's watchdog counts the object's progress along the path from
  // the first tick; in a room the robot first crosses it to the object:
  // twice that drive's time more before "no progress" or a timeout.
  const double travel_s = 2.0 * (c.world.robotPose().position() - at).norm() / std::max(0.01, skill.v_max);
  skill.no_progress_window += travel_s;
  skill.timeout += travel_s;
  sp.stale_timeout = scene.robot.safety.state_timeout;
  sp.monitor = scene.monitor;
  sp.time_limit = scene.sim.time_limit + travel_s;
  sp.log_states = false;
  return s;
}

}  // namespace cp::pipeline
