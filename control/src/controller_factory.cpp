#include "control/controller_factory.hpp"

#include <algorithm>

#include "control/authors_controller.hpp"
#include "control/reactive_controller.hpp"
#include "core/errors.hpp"

namespace cp::control {

std::vector<std::string> controllerNames() {
  return {"paper", "authors", "dipole", "lookahead", "no_compensation", "no_adaptation", "zeta1", "ours"};
}

SkillParams withImprovements(SkillParams p) {
  // Keys the scene set explicitly keep the scene's value.
  auto set = [&](const char* key, auto& member, auto value) {
    if (!p.isExplicit(key)) member = value;
  };
  set("target_margin", p.target_margin, 0.15);        // Eq. 2 keeps 15 cm in reserve: shorter shortcuts,
                                                     // the object stays nearer the path
  set("corridor_guard", p.corridor_guard, 0.12);      // the robot's disc stays inside the corridor
  set("relocate_clearance", p.relocate_clearance, 0.10);  // orbit clear of the object while relocating
  // Eq. 6 and Eq. 7 off: measured in both Box2D worlds (control's check world
  // and sim/ through `corridor_push eval`), they cost deliveries and time.
  set("compensation", p.compensation, false);
  set("speed_modulation", p.speed_modulation, false);
  set("forget_prior", p.forget_prior, false);         // keep the prior: sigma_alpha stays wide enough for curves
  set("approach_behind", p.approach_behind, true);    // reach the pushing pose without dragging the object
  set("goal_slowdown_distance", p.goal_slowdown_distance, 0.15);  // do not overshoot the goal (0.3: the last 0.3 m took 5-9 s)
  set("goal_slowdown_min_speed", p.goal_slowdown_min_speed, 0.06);  // but do not creep to it either
  set("done_margin", p.done_margin, 0.03);            // stop inside the tolerance, not on its noisy edge
  set("fit_fallback_range", p.fit_fallback_range, 1.0);  // near the goal, a fallback target the robot can push from inside
  set("push_align_gain", p.push_align_gain, 2.0);     // slide back onto the push line while pushing (time ratio)
  set("push_align_max_slip", p.push_align_max_slip, 0.5);  // but not round an object that goes its own way:
  set("response_rail_gate", p.response_rail_gate, true);     // a rail as the learned response model judges it
  set("push_align_narrow_gain", p.push_align_narrow_gain, 2.0);  // and where it cannot pass the object (w = 1.0)
  set("target_min_d_max", p.target_min_d_max, 0.05);  // but the margin never leaves Eq. 2 infeasible (small objects)
  set("push_steer_gain", p.push_steer_gain, 0.3);     // an object that keeps its own direction is pushed across it
  set("push_steer_max", p.push_steer_max, 0.35);
  set("push_steer_alpha", p.push_steer_alpha, 0.2);
  set("push_yaw_steer_gain", p.push_yaw_steer_gain, 1.0);  // while pushing, turn against gamma: the bumper drags
  set("push_yaw_steer_max", p.push_yaw_steer_max, 0.5);    // the object back onto the push line
  set("heading_gain", p.heading_gain, 5.0);           // turn to face the object quickly: a turning bumper drags
                                                     // what it touches, and a slow turn drags longer
  return p;
}

std::unique_ptr<PushController> makeController(const std::string& name, const SkillParams& params) {
  SkillParams p = params;
  if (name == "paper") return std::make_unique<ReactivePushController>(name, p);
  if (name == "authors") return std::make_unique<AuthorsPushController>(p, name);
  if (name == "dipole") return std::make_unique<ReactivePushController>(name, p, MotionLaw::Dipole);
  if (name == "lookahead")
    return std::make_unique<ReactivePushController>(name, p, MotionLaw::PaperBlend, TargetMode::FixedLookahead);
  if (name == "no_compensation") {
    p.compensation = false;
    p.speed_modulation = false;
    return std::make_unique<ReactivePushController>(name, p);
  }
  if (name == "no_adaptation") {
    p.adaptation = false;
    return std::make_unique<ReactivePushController>(name, p);
  }
  if (name == "zeta1") {
    p.zeta_override = 1.0;
    return std::make_unique<ReactivePushController>(name, p);
  }
  if (name == "ours") return std::make_unique<ReactivePushController>(name, withImprovements(p));
  std::string valid;
  for (const auto& n : controllerNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown controller '" + name + "' (valid: " + valid + ")");
}

}  // namespace cp::control
