#pragma once
// Runs a sweep (one shard of it) into an output folder: sweep.yaml first
// (complete: false) with the estimated cost in the log, then trials.csv and
// trials_exact.csv row by row as the trials finish, summary.md, the figures,
// and sweep.yaml again with complete: true, the trial count and the CPU time
// measured. A folder whose sweep.yaml says complete holds every output.
#include <filesystem>
#include <string>

#include "eval/sweep.hpp"

namespace cp::eval {

struct SweepRunOptions {
  int jobs = 1;         ///< parallel trials
  bool figures = true;  ///< false: --no-figures
};

/// Returns summary.md's text. InputError / RuntimeFault as streamBatch and the writers.
std::string runSweep(const Sweep& sweep, const std::filesystem::path& out, const SweepRunOptions& run);

/// Copies --config's file into `out` as sweep_config.yaml (what `eval merge`
/// rebuilds the sweep from); nothing without a config.
void copySweepConfig(const Sweep& sweep, const std::filesystem::path& out);

}  // namespace cp::eval
