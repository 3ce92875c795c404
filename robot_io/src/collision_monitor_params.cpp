#include "robot_io/collision_monitor_params.hpp"

#include "core/angles.hpp"

namespace cp::robot_io {

namespace {

using P = CollisionMonitorParams;

std::vector<MonitorParamDecl> declare() {
  // Defaults: a person walks at up to 1.4 m/s; the push runs at 0.15 m/s;
  // the embedded scene's camera delivers a frame 0.05 s after exposure and
  // the loop acts on it within a 1/30 s tick, so 0.15 s of latency covers
  // both with room for perception's time.
  return {
      {"enabled", &P::enabled, 0, 1, "", "false: the monitor is off (the push ignores movers)"},
      {"horizon", &P::horizon, 0.1, 10, "s", "the swept areas and the movers are predicted this far ahead"},
      {"latency", &P::latency, 0, 2, "s", "from a mover's exposure to the command at the robot (the stop zone grows by v x latency)"},
      {"stop_margin", &P::stop_margin, 0, 2, "m", "gap kept to a mover beyond the stopping distance"},
      {"slowdown_distance", &P::slowdown_distance, 0, 10, "m", "travel beyond the stop zone over which the speed scales down linearly"},
      {"min_scale", &P::min_scale, 0, 1, "", "a slowdown scale below this stops"},
      {"corridor_ahead", &P::corridor_ahead, 0, 20, "m", "length of corridor ahead of the object that must be clear"},
      {"range_stop_distance", &P::range_stop_distance, 0, 1, "m", "a distance sensor reading below this in the direction of motion stops"},
      {"range_cone", &P::range_cone, 0, kPi, "rad", "half-angle around the direction of motion for the distance sensors"},
      {"range_timeout", &P::range_timeout, 0, 10, "s", "older distance readings are ignored"},
      {"object_tolerance", &P::object_tolerance, 0, 1, "m", "a reading ending this close to the object's disc is the object"},
      {"mover_timeout", &P::mover_timeout, 0, 10, "s", "a mover measured this recently is predicted at its velocity"},
      {"mover_hold", &P::mover_hold, 0, 60, "s", "then kept standing at its last position this long, then dropped"},
      {"stuck_timeout", &P::stuck_timeout, 0.5, 600, "s", "stopped for a mover this long: replan around it (or wait, saying so)"},
      {"replan_inflation", &P::replan_inflation, 0, 2, "m", "added to a mover's radius when it becomes an obstacle of the replan"},
  };
}

}  // namespace

const std::vector<MonitorParamDecl>& monitorParamDecls() {
  static const std::vector<MonitorParamDecl> decls = declare();
  return decls;
}

CollisionMonitorParams loadCollisionMonitorParams(const YamlReader& section) {
  return readDeclared(section, monitorParamDecls());
}

std::string monitorParamsMarkdownTable() { return declaredMarkdownTable(monitorParamDecls()); }

}  // namespace cp::robot_io
