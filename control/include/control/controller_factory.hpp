#pragma once
// Builds any controller by name; every comparison runs them behind the same
// interface (PushController).
#include <memory>
#include <string>
#include <vector>

#include "control/params.hpp"
#include "control/push_controller.hpp"

namespace cp::control {

/// paper           the paper's skill, Eq. 1-7, as written.
/// authors         the authors' published implementation (squirrel_manipulation), authors_* params.
/// dipole          Igarashi et al.'s dipole field towards the same target point.
/// lookahead       the paper's controller with a fixed-lookahead target (pure-pursuit style).
/// no_compensation the paper without Eq. 6 and without the Eq. 7 speed modulation.
/// no_adaptation   the paper with mu_alpha, sigma_alpha, mu_gamma frozen at their priors.
/// zeta1           the paper with zeta forced to 1 in Eq. 1-2.
/// ours            the paper plus the [ours] improvements switched on.
/// Each runs `p` with its preset (skill_presets.hpp) applied, except the keys
/// the scene set. Unknown name: cp::InputError listing the valid ones; the
/// resulting parameters are validated here (validate), once.
std::unique_ptr<PushController> makeController(const std::string& name, const SkillParams& p);

std::vector<std::string> controllerNames();

}  // namespace cp::control
