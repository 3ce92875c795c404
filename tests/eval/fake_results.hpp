#pragma once
// A trial's result without running it, for the report and figure tests.
#include <string>

#include "eval/trial_runner.hpp"

namespace eval_test {

inline cp::eval::TrialResult fakeResult(const std::string& ctrl, const std::string& path, double w, bool delivered,
                                        bool violated) {
  cp::eval::TrialResult r;
  r.spec = {ctrl, path, w, "box", 0, 1};
  r.delivered = delivered;
  r.corridor_violated = violated;
  return r;
}

}  // namespace eval_test
