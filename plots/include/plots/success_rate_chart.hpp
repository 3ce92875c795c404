#pragma once
// A bar chart of the paper's Table I for one controller: success rate per
// corridor width (groups, wide to narrow) and path (bars), with the paper's
// real-robot rates as markers where given.
#include <string>
#include <vector>

#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

struct SuccessCell {
  std::string path;   ///< straight | sine | ...
  double width = 0;   ///< corridor width w [m]
  int trials = 0;
  int successes = 0;
  double reference_percent = kNaN;  ///< the paper's rate for this cell, NaN if none
};

struct SuccessTable {
  std::string controller;
  std::vector<SuccessCell> cells;
  std::string reference_label = "paper (real robot)";
};

/// InputError when a cell has successes > trials or a negative count.
FigureFiles writeSuccessRateChart(const std::filesystem::path& stem, const SuccessTable& table);

}  // namespace cp::plots
