#pragma once
// What a sweep costs: an estimate before it runs, from the CPU time a trial
// took per sensing mode on the development machine (bench/eval/README.md,
// "Cost of a trial": `eval --trials 1 --jobs 1` per mode, user + system CPU
// seconds over the trials), and the CPU time it measured once it ran.
#include <cstdint>
#include <string>

#include "eval/trial_runner.hpp"

namespace cp::eval {

/// Measured CPU seconds per trial (start-up and summary included) of samples
/// of the default protocol (ours, data/objects.yaml, 240 s time limit), for
/// the sensing and camera of `cfg`. A trial's cost follows its simulated
/// length (a trial that runs to the time limit costs most), so a sweep of
/// other cells may take half or twice the estimate.
double cpuSecondsPerTrial(const TrialConfig& cfg);

/// "88 trials, estimated 0.32 CPU-hours (13 CPU-s per trial, sensing vision, camera overhead)".
std::string costEstimateText(std::uint64_t trials, const TrialConfig& cfg);

/// summary.md's "## Cost" section: the estimate only (the same for a sweep
/// run whole and merged from shards); the measured CPU time differs from run
/// to run and goes to sweep.yaml and the log.
std::string costEstimateMarkdown(std::uint64_t trials, const TrialConfig& cfg);

/// CPU seconds (user + system, every thread) this process has used.
double processCpuSeconds();

}  // namespace cp::eval
