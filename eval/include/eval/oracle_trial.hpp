#pragma once
// The oracle's trial (`--controllers oracle`): a search over whole policies
// (eval/oracle_policies.hpp) in exact copies of the trial's world. Each
// policy is run on the trial itself - the same seed, start poses, world,
// movers, session, safety layer and judge - and the best outcome is the
// oracle's: the simulator is deterministic, so the copy's run is what the
// policy would do in the trial, and the oracle, knowing that, runs the best
// one. It plans once per trial, over the whole trial (the planning horizon
// is the trial), rather than rolling short pieces forward: with an exact
// model a whole-trial rollout never mistakes a push that pays off late
// (going round the object first) for a worse one; the `A>B` policies
// re-plan once, where A gives up.
//
// Best: a success (delivered inside the corridor); then a delivery with
// only the robot's disc past the edge; then any delivery, the shallower
// excursion first; then the object's smaller distance from the goal. The
// search stops at the first success.
#include <string>
#include <vector>

#include "eval/oracle_policies.hpp"
#include "eval/trial_runner.hpp"

namespace cp::eval {

/// Whether outcome `a` is better than `b` by the order above.
bool betterOutcome(const TrialResult& a, const TrialResult& b);

struct OracleSearch {
  /// The oracle's result: the kept policy's trial, controller `oracle`, its
  /// reason followed by " [oracle: <policy>]".
  TrialResult best;
  std::string policy;  ///< the kept policy
  /// Every policy tried, in order, with its own result.
  std::vector<std::pair<std::string, TrialResult>> tried;
};

/// Tries `policies` (the oracle's library by default) on trial `spec`, in
/// order, until one succeeds (or all of them, with `try_all`).
OracleSearch searchOracleTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg,
                               bool try_all = false, const std::vector<OraclePolicy>& policies = oraclePolicies());

/// searchOracleTrial's result alone: what runTrial returns for the oracle.
TrialResult runOracleTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg);

}  // namespace cp::eval
