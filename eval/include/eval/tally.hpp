#pragma once
// What an evaluation keeps of its trials while they stream past: per
// (controller, path, width) cell the counts of Table I and bounded samples
// for the efficiency medians. Its size depends on the number of cells, never
// on the number of trials, so `eval --trials 100000000` runs in constant
// memory; trials.csv holds every trial.
#include <cstdint>
#include <string>
#include <vector>

#include "eval/trial_runner.hpp"

namespace cp::eval {

/// The median (the mean of the two middle values for an even count); NaN when empty.
double medianOf(std::vector<double> values);

/// Values of one quantity, exactly while at most kCapacity have been added,
/// then a uniform sample of kCapacity of them (reservoir sampling with a fixed
/// seed, so a sweep's summary stays reproducible). 2^15 doubles is 256 kB; a
/// median over that many of a cell's trials is within a fraction of a percent
/// of the exact one.
class BoundedSample {
 public:
  static constexpr std::size_t kCapacity = std::size_t{1} << 15;
  void add(double v);
  /// Median of the values kept (of all of them while exact); NaN when empty.
  double median() const;
  std::uint64_t count() const { return seen_; }
  bool exact() const { return seen_ <= kCapacity; }

 private:
  std::vector<double> values_;
  std::uint64_t seen_ = 0;
  std::uint64_t rng_ = 0x2545f4914f6cdd1dULL;
};

/// One (controller, path, width) cell.
struct TallyCell {
  std::string controller;
  std::string path;
  double width = 0.0;
  std::uint64_t trials = 0;
  std::uint64_t success = 0;
  std::uint64_t delivered = 0;
  std::uint64_t success_object_only = 0;  ///< delivered and the object's disc never left the corridor
  BoundedSample delivered_time_s;      ///< time of each delivered trial
  BoundedSample delivered_path_ratio;  ///< robot path / object path of each delivered trial that moved the object
};

class EvalTally {
 public:
  void add(const TrialResult& r);
  /// Cells in the order the trials first named them.
  const std::vector<TallyCell>& cells() const { return cells_; }
  /// The cell of (controller, path, width); nullptr when no trial had it.
  const TallyCell* find(const std::string& controller, const std::string& path, double width) const;
  /// Controllers, then paths, in the order the trials first named them.
  const std::vector<std::string>& controllers() const { return controllers_; }
  const std::vector<std::string>& paths() const { return paths_; }
  std::uint64_t trials() const { return trials_; }
  double simulatedSeconds() const { return sim_time_s_; }

 private:
  std::vector<TallyCell> cells_;
  std::vector<std::string> controllers_;
  std::vector<std::string> paths_;
  std::uint64_t trials_ = 0;
  double sim_time_s_ = 0.0;
};

/// Tally of a vector of results (small sweeps and tests).
EvalTally tallyOf(const std::vector<TrialResult>& results);

}  // namespace cp::eval
