#pragma once
// A sweep built from eval's options: the protocol's options, the trial's
// configuration (--config's controller: and eval: sections, the sensing and
// its cameras, the limits), the object set and the plan of one shard. One
// function builds it for `eval` and for `eval merge`, so a merge rebuilds
// exactly the sweep its shards ran (its figures re-run the example trials).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "eval/class_tally.hpp"
#include "eval/object_choice.hpp"
#include "eval/protocol.hpp"
#include "eval/report.hpp"
#include "eval/trial_runner.hpp"

namespace cp::eval {

/// Every option of `eval` that decides its trials (docs/cli.md), as given:
/// an unset optional is an option not given (the protocol's or the config's value).
struct SweepOptions {
  std::vector<std::string> controllers{"ours", "paper", "dipole", "lookahead"};
  std::vector<std::string> paths{"straight", "sine"};
  std::vector<double> widths{1.8, 1.6, 1.4, 1.0};
  std::string objects = "all";
  std::string objects_file;                  ///< empty: the protocol's file in the data directory
  std::optional<std::uint64_t> object_seed;  ///< --objects random:N only
  std::string protocol = "ours";
  std::optional<int> trials;
  std::uint64_t seed = 1;
  std::string sensing = "noisy";
  std::optional<std::string> camera;  ///< --sensing vision only
  std::string movers;                 ///< --movers (eval/mover_scenarios.hpp); empty: none
  std::optional<double> time_limit;
  std::optional<double> goal_tolerance;
  std::string config;  ///< --config; empty: none
  int shard_index = 1;
  int shard_count = 1;
};

struct Sweep {
  SweepOptions options;
  ProtocolPreset preset;
  ProtocolOptions protocol;
  TrialConfig trial;
  SweepObjects chosen;                   ///< the set as read or drawn
  std::vector<sim::ObjectSpec> objects;  ///< with the config's object overrides
  std::vector<std::string> names;        ///< of `objects`
  /// The trials of this sweep's shard, computed on demand.
  TrialPlan plan() const { return TrialPlan(protocol, names); }
};

/// Checks and builds the sweep: InputError (exit 2) naming the option or the
/// file and key for an unknown controller, protocol, path or object, a
/// width outside the robot's reach, --camera without --sensing vision, a bad
/// --config.
Sweep prepareSweep(const SweepOptions& options);

/// summary.md's options: the protocol, V_max, the tables per object class
/// and what `trials` trials were estimated to cost (sweep_cost.hpp). The same
/// for a sweep run whole and for its shards merged.
SummaryOptions sweepSummaryOptions(const Sweep& sweep, const ClassTally& classes, std::uint64_t trials);

}  // namespace cp::eval
