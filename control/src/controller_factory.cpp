#include "control/controller_factory.hpp"

#include "control/reactive_controller.hpp"
#include "core/errors.hpp"

namespace cp::control {

std::vector<std::string> controllerNames() {
  return {"paper", "dipole", "lookahead", "no_compensation", "no_adaptation", "zeta1", "ours"};
}

SkillParams withImprovements(SkillParams p) {
  p.type = "ours";
  p.forget_prior = false;          // keep the prior: sigma_alpha stays wide enough to push through curves
  p.approach_behind = true;        // reach the pushing pose without dragging the object
  p.relocate_clearance = 0.05;     // orbit clear of the object while relocating
  p.goal_slowdown_distance = 0.3;  // do not overshoot the goal tolerance
  p.target_margin = 0.15;          // Eq. 2 keeps 15 cm of the corridor in reserve: shorter shortcuts,
                                   // the object stays nearer the path
  p.corridor_guard = 0.12;         // the robot's disc stays inside the corridor while relocating
  return p;
}

std::unique_ptr<PushController> makeController(const std::string& name, const SkillParams& params) {
  SkillParams p = params;
  if (name == "paper") return std::make_unique<ReactivePushController>(name, p);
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
  // Parameters loaded with `type: ours` already hold the improved defaults
  // (and the scene's overrides of them); anything else gets them here.
  if (name == "ours") return std::make_unique<ReactivePushController>(name, p.type == "ours" ? p : withImprovements(p));
  std::string valid;
  for (const auto& n : controllerNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown controller '" + name + "' (valid: " + valid + ")");
}

}  // namespace cp::control
