#pragma once
// The tables of an evaluation: trials.csv (one row per trial) and
// summary.md (the paper's Table I per controller, plus delivery-only rates).
#include <filesystem>
#include <vector>

#include "eval/trial_runner.hpp"

namespace cp::eval {

void writeTrialsCsv(const std::vector<TrialResult>& results, const std::filesystem::path& file);

/// Rate of a predicate over the results of one (controller, path, width) cell; NaN when empty.
struct CellRates {
  int trials = 0;
  int success = 0;
  int delivered = 0;
};

/// Markdown summary: per controller, success rates (rows: paths, columns:
/// widths), then delivery-only rates, then the paper's Table I for reference.
std::string summaryMarkdown(const std::vector<TrialResult>& results);
void writeSummary(const std::vector<TrialResult>& results, const std::filesystem::path& file);

}  // namespace cp::eval
