#include "eval/world_config.hpp"

#include "robot_io/safety_layer.hpp"
#include "sim/sim_config.hpp"

namespace cp::eval {

namespace {
std::optional<double> optionalNumber(const YamlReader& r, const std::string& key, double lo, double hi) {
  if (!r.has(key)) return std::nullopt;
  return r.number(key, 0.0, lo, hi);
}
}  // namespace

void readEvalSection(const YamlReader& ev, TrialConfig& cfg, ObjectOverrides& objects) {
  cfg.time_limit = ev.number("time_limit", cfg.time_limit, kTimeLimitRange.lo, kTimeLimitRange.hi);
  // The judge's tolerance and the staleness limit patch the scene (its
  // goal_tolerance, robot.safety.state_timeout), which the session is built from.
  pipeline::Scene& scene = cfg.scene;
  scene.goal_tolerance = ev.number("goal_tolerance", scene.goal_tolerance, kGoalToleranceRange.lo, kGoalToleranceRange.hi);
  cfg.control_dt = ev.number("control_dt", cfg.control_dt, 0.005, 0.5);
  robot_io::SafetyParams& sp = scene.robot.safety;
  sp.state_timeout = ev.number("stale_timeout", sp.state_timeout, 0.01, 2.0);
  cfg.sensing = ev.get<std::string>("sensing", cfg.sensing);
  cfg.world = sim::readWorldParams(ev.childOrEmpty("world"), cfg.world);
  cfg.noise = sim::readNoiseParams(ev.childOrEmpty("noise"), cfg.noise);
  const YamlReader safety = ev.childOrEmpty("safety");
  using B = robot_io::SafetyBounds;
  sp.max_linear_accel = safety.number("max_linear_accel", sp.max_linear_accel, 0.05, B::kMaxLinearAccel);
  sp.max_angular_accel = safety.number("max_angular_accel", sp.max_angular_accel, 0.1, B::kMaxAngularAccel);
  const YamlReader o = ev.childOrEmpty("objects");
  objects.contact_friction = optionalNumber(o, "contact_friction", 0.0, 2.0);
  objects.floor_friction = optionalNumber(o, "floor_friction", 0.01, 2.0);
  objects.easy_axis_ratio = optionalNumber(o, "easy_axis_ratio", 0.01, 1.0);
  objects.support_spacing = optionalNumber(o, "support_spacing", 0.005, 0.5);
  objects.drop_patches = !o.get<bool>("patches", true);
  ev.rejectUnreadKeys();
}

void applyObjectOverrides(std::vector<sim::ObjectSpec>& objects, const ObjectOverrides& o) {
  for (sim::ObjectSpec& s : objects) {
    if (o.contact_friction) s.contact_friction = *o.contact_friction;
    if (o.floor_friction) s.friction.coefficient = *o.floor_friction;
    if (o.easy_axis_ratio) s.friction.easy_axis_ratio = *o.easy_axis_ratio;
    if (o.support_spacing) s.friction.support_spacing = *o.support_spacing;
    if (o.drop_patches) s.friction.patches.clear();
  }
}

}  // namespace cp::eval
