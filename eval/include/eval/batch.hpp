#pragma once
// Runs many trials on a pool of worker threads. Results come back in the
// order of the specs, whatever the number of jobs, so a sweep is
// reproducible bit for bit.
#include <cstdint>
#include <functional>
#include <vector>

#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"

namespace cp::eval {

/// Called after each finished trial with (done, total); from worker threads,
/// serialised by the batch.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// Receives each finished trial, in the order of the specs, one call at a time.
using ResultSink = std::function<void(const TrialResult&)>;

/// How many trials may run or wait for an earlier one per job: the results
/// held at any time, whatever the number of trials.
constexpr std::size_t kTrialsInFlightPerJob = 4;

/// Runs trials 0 .. count - 1 (`spec_of(i)` gives the i-th) on `jobs`
/// threads and hands each result to `sink` as soon as every earlier one has
/// gone: memory holds at most jobs x kTrialsInFlightPerJob results, however
/// large `count`. An exception of a trial or of the sink stops the batch
/// (no new trial starts) and is rethrown once the running trials finished.
void streamBatch(std::uint64_t count, const std::function<TrialSpec(std::uint64_t)>& spec_of,
                 const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg, int jobs,
                 const ResultSink& sink, const ProgressFn& progress = {});

/// Every trial of the plan, streamed (above).
void streamBatch(const TrialPlan& plan, const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg,
                 int jobs, const ResultSink& sink, const ProgressFn& progress = {});

/// The results of a small sweep in a vector (its object names checked before any trial runs).
std::vector<TrialResult> runBatch(const std::vector<TrialSpec>& specs, const std::vector<sim::ObjectSpec>& objects,
                                  const TrialConfig& cfg, int jobs, const ProgressFn& progress = {});

/// Progress on stderr: on a terminal a bar ("[#####.....] 123/480 trials")
/// redrawn in place; otherwise (a log file, a pipe) one line per 10 % done
/// ("eval: 48/480 trials (10 %)"), 11 lines at most.
ProgressFn stderrProgressBar();

}  // namespace cp::eval
