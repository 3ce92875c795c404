#pragma once
// Which trials could be done at all: a trial is feasible when the oracle
// (eval/oracle_controller.hpp) or any other controller of the sweep
// delivered the same trial, the one with the same path, width, object and
// trial index (so the same seed, start poses and noise): a delivery proves
// it can be done. The oracle runs `ours` on the trial among its policies,
// so it delivers what `ours` delivers; another controller's delivery still
// counts (the oracle does not try every baseline). The trials nobody delivered are infeasible and are
// counted apart, beside the oracle's own failures. Per (controller, path,
// width) cell summary.md gives every controller's rates over all its trials
// and over the feasible ones. Without an oracle trial nothing is feasible:
// the section needs the oracle's run.
//
// Unlike EvalTally this keeps a few bytes per trial (about 40 per (path,
// width, object, trial) in a hash map: the join waits for the oracle's
// outcome, which may come before or after the others' in the plan's order),
// and only when the sweep runs the oracle.
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "eval/trial_runner.hpp"

namespace cp::eval {

class FeasibilityTally {
 public:
  /// Counts the trial; ignored once 16 controllers are known (a sweep names a few).
  void add(const TrialResult& r);
  /// Whether any oracle trial was added.
  bool hasOracle() const { return oracle_index_ >= 0; }

  struct Cell {
    std::string controller;
    std::string path;
    double width = 0.0;
    std::uint64_t trials = 0, success = 0, delivered = 0;                    ///< over all its trials
    std::uint64_t feasible = 0, feasible_success = 0, feasible_delivered = 0;  ///< over the feasible ones
  };
  /// Every (controller, path, width) cell, in the order the trials first named them.
  std::vector<Cell> cells() const;

  /// The oracle's trials of (path, width), how many of them nobody
  /// delivered (infeasible) and how many the oracle did not.
  struct Infeasible {
    std::uint64_t oracle_trials = 0;
    std::uint64_t infeasible = 0;
    std::uint64_t oracle_failed = 0;
  };
  Infeasible infeasible(const std::string& path, double width) const;
  std::uint64_t infeasibleTotal() const;

  /// "## Feasibility": the infeasible count per (path, width) and each
  /// cell's rates over all trials and over the feasible ones; empty
  /// without an oracle trial.
  std::string markdown() const;

 private:
  static constexpr int kMaxControllers = 16;
  int indexOf(std::vector<std::string>& names, const std::string& name);
  int widthIndex(double w);
  std::vector<std::string> controllers_, paths_, objects_;
  std::vector<double> widths_;
  int oracle_index_ = -1;
  /// (path, width, object, trial) packed -> 4 bits per controller: ran, delivered, success.
  std::unordered_map<std::uint64_t, std::uint64_t> outcomes_;
  /// The cells in first-seen order: (controller, path, width) indices.
  std::vector<std::array<int, 3>> cell_order_;
};

}  // namespace cp::eval
