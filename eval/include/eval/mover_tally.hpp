#pragma once
// summary.md's "Movers" section (eval --movers): per controller the trials,
// the contacts (and the trials with any), the share delivered, the median
// and the largest time the collision monitor held the push stopped (the
// time lost to movers), the smallest true gap to a mover, the replans; and
// how many trials drew each kind.
#include <map>
#include <string>
#include <vector>

#include "eval/trial_runner.hpp"

namespace cp::eval {

class MoverTally {
 public:
  void add(const TrialResult& r);
  /// Empty when no trial had movers.
  std::string markdown() const;

 private:
  struct Row {
    long trials = 0, delivered = 0, contacts = 0, trials_with_contact = 0, replans = 0;
    double min_clearance = 1e9;
    std::vector<double> stopped;
  };
  std::map<std::string, Row> rows_;    ///< by controller
  std::map<std::string, long> kinds_;  ///< trials per kind drawn
};

}  // namespace cp::eval
