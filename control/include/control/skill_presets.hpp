#pragma once
// The named controllers as parameter sets: for each, the keys whose values
// differ from the declared defaults (skill_param_table.hpp), written once in
// skill_presets.cpp. `paper`, `authors`, `dipole` and `lookahead` run the
// defaults (the last two differ in their motion law / target, not in a value).
#include <string>
#include <vector>

#include "control/params.hpp"

namespace cp::control {

struct PresetEntry {
  const char* key;    ///< a declared key
  const char* value;  ///< as in YAML: "0.15", "true"
};

/// The preset of `controller` (empty when it runs the defaults or is unknown).
const std::vector<PresetEntry>& presetOf(const std::string& controller);

/// `p` with `controller`'s preset applied, except the keys the scene set
/// (p.explicit_keys), which keep the scene's values.
SkillParams applyPreset(const std::string& controller, SkillParams p);

}  // namespace cp::control
