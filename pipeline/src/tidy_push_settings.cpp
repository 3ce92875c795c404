#include "pipeline/tidy_push_settings.hpp"

#include <algorithm>
#include <limits>

#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"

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
  // The scene's session as every mode takes it (session_setup.hpp); a room
  // decides the push's target, the object's known radius and no state log.
  SessionOverrides overrides;
  overrides.goal = target;
  overrides.object_radius = obj.radius();
  overrides.log_states = false;
  const SessionSetup setup = sessionSetup(scene, overrides);
  TidyPushSettings s;
  s.session = setup.session;
  s.skill = setup.skill;
  SessionParams& sp = s.session;
  control::SkillParams& skill = s.skill;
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
  sp.time_limit = scene.sim.time_limit + travel_s;
  return s;
}

}  // namespace cp::pipeline
