#pragma once
// The `eval:` mapping of an eval --config file: the trial's limits and the
// properties of the simulated world, each one a key with its range, so a
// sweep can change one property at a time and measure what it does
// (bench/eval/README.md: which property of our world keeps the authors'
// controller from Table I). Nothing here changes a default: a missing key keeps it.
#include <optional>
#include <vector>

#include "core/config.hpp"
#include "eval/trial_runner.hpp"
#include "sim/object_set.hpp"

namespace cp::eval {

/// The ranges of the trial's limits, shared by the `eval:` keys and eval's
/// --time-limit / --goal-tolerance options.
struct LimitRange {
  double lo;
  double hi;
};
constexpr LimitRange kTimeLimitRange{1.0, 3600.0};    ///< s of simulated time per trial
constexpr LimitRange kGoalToleranceRange{0.01, 1.0};  ///< m, the judge's tolerance

/// Changes applied to every object of the set (the friction model and the
/// contact with the robot); unset = as the object file says.
struct ObjectOverrides {
  std::optional<double> contact_friction;  ///< robot-object Coulomb coefficient
  std::optional<double> floor_friction;    ///< object-floor coefficient (before world.floor_friction_scale)
  std::optional<double> easy_axis_ratio;   ///< anisotropy; 1 = isotropic
  std::optional<double> support_spacing;   ///< m, grid of the floor-friction points (coarse = few points)
  bool drop_patches = false;               ///< true: no friction patches (uniform friction)
  bool any() const {
    return contact_friction || floor_friction || easy_axis_ratio || support_spacing || drop_patches;
  }
};

/// Reads `eval: {time_limit, goal_tolerance, control_dt, stale_timeout,
/// sensing, world: {...}, noise: {...}, safety: {...}, objects: {...}}`
/// into `cfg` and `objects` (goal_tolerance into cfg.scene.goal_tolerance,
/// stale_timeout and safety into cfg.scene.robot.safety: the scene the
/// trial's session is built from): world and noise take the keys of
/// sim::readWorldParams / readNoiseParams, safety `max_linear_accel` and
/// `max_angular_accel`, objects the fields of ObjectOverrides (`patches:
/// false` drops the patches). A key outside its range or unknown throws
/// cp::InputError naming the file and the key.
void readEvalSection(const YamlReader& ev, TrialConfig& cfg, ObjectOverrides& objects);

/// Applies the overrides to every object.
void applyObjectOverrides(std::vector<sim::ObjectSpec>& objects, const ObjectOverrides& o);

}  // namespace cp::eval
