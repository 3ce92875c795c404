#pragma once
// The oracle's library of whole policies (eval/oracle_trial.hpp tries each
// on a trial in an exact copy of its world and keeps the best). Every
// policy is a controller behind the PushController interface, fed either
// the trial's own sensing or perfect sensing (the simulator's true poses):
//
//   ours-sensed     control's `ours` on the trial's own sensing: the very
//                   trial `ours` runs (same seed, start and noise), so the
//                   oracle delivers at least what `ours` delivers.
//   ours            `ours` on perfect sensing.
//   ours-inside     `ours` keeping the robot's disc inside the corridor
//                   where it cannot pass the object (corridor_guard_room 0,
//                   room past the edge only after 10 s stuck:
//                   stall_room_time 10), for the narrow corridors.
//   ours-slow       `ours` at 0.6 x V_max: less glide, less slip off the bumper.
//   ours-left/right `ours` told the object is 0.35 radii to the left/right
//                   of where it is (across the robot's view of it), so it
//                   pushes that far off the centre and turns the object
//                   while it pushes (an easy rolling axis turned onto the path).
//   dipole, paper   control's baselines on perfect sensing.
//   mpc             sampling-based model-predictive control over raw push
//                   primitives in copies of the world (OracleController).
//   A>B             A until it gives up (state Failed: no progress, object
//                   lost), then B from where A left the object.
//
// Internal names: eval runs them as controller "oracle:<policy>", never
// named by a user (--controllers knows `oracle` only).
#include <memory>
#include <string>
#include <vector>

#include "control/params.hpp"
#include "control/push_controller.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::eval {

/// The prefix of an oracle policy's internal controller name.
inline constexpr const char* kOraclePolicyPrefix = "oracle:";

struct OraclePolicy {
  std::string name;       ///< as in the list above
  bool perfect_sensing;   ///< true: the simulator's true poses; false: the trial's own sensing
};

/// The policies in the order the oracle tries them: cheapest and likeliest
/// first (the search stops at the first success).
const std::vector<OraclePolicy>& oraclePolicies();

/// Whether `controller` names an oracle policy ("oracle:<policy>").
bool isOraclePolicy(const std::string& controller);

/// The controller of policy `name` (without the prefix) on the trial's world
/// `truth` (read by mpc only); `skill` is the trial's skill. cp::InputError
/// for an unknown policy.
std::unique_ptr<control::PushController> makeOraclePolicy(const std::string& name, const control::SkillParams& skill,
                                                           const sim::World& truth, const sim::ObjectSpec& object,
                                                           double judge_tolerance);

}  // namespace cp::eval
