#include "control/controller_factory.hpp"

#include <algorithm>

#include "control/authors_controller.hpp"
#include "control/reactive_controller.hpp"
#include "control/skill_presets.hpp"
#include "core/errors.hpp"

namespace cp::control {

std::vector<std::string> controllerNames() {
  return {"paper", "authors", "dipole", "lookahead", "no_compensation", "no_adaptation", "zeta1", "ours"};
}

std::unique_ptr<PushController> makeController(const std::string& name, const SkillParams& params) {
  const auto names = controllerNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string valid;
    for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("unknown controller '" + name + "' (valid: " + valid + ")");
  }
  // The one check of the values the controller runs: the scene's, with the preset on top.
  const SkillParams p = applyPreset(name, params);
  validate(p);
  if (name == "authors") return std::make_unique<AuthorsPushController>(p, name);
  if (name == "dipole") return std::make_unique<ReactivePushController>(name, p, MotionLaw::Dipole);
  if (name == "lookahead")
    return std::make_unique<ReactivePushController>(name, p, MotionLaw::PaperBlend, TargetMode::FixedLookahead);
  return std::make_unique<ReactivePushController>(name, p);
}

}  // namespace cp::control
