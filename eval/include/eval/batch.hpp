#pragma once
// Runs many trials on a pool of worker threads. Results come back in the
// order of the specs, whatever the number of jobs, so a sweep is
// reproducible bit for bit.
#include <functional>
#include <vector>

#include "eval/trial_runner.hpp"

namespace cp::eval {

/// Called after each finished trial with (done, total); from worker threads,
/// serialised by the batch.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

std::vector<TrialResult> runBatch(const std::vector<TrialSpec>& specs, const std::vector<sim::ObjectSpec>& objects,
                                  const TrialConfig& cfg, int jobs, const ProgressFn& progress = {});

/// A progress bar on stderr ("[#####.....] 123/480 trials"), redrawn in place.
ProgressFn stderrProgressBar();

}  // namespace cp::eval
