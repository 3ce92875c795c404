#pragma once
// Efficiency beside success (bench/eval/README.md): per cell (path, corridor
// width), for every controller, the median time to deliver relative to path
// length / V_max, and the median robot path / object path, over the
// delivered trials. Two stacked bar panels, one bar per controller in each cell;
// 1 is the ideal of both (straight at V_max, the robot never leaving the
// object).
#include <string>
#include <vector>

#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

struct EfficiencyCell {
  std::string controller;
  std::string path;          ///< straight | sine | ...
  double width = 0;          ///< corridor width w [m]
  int delivered = 0;         ///< trials the medians are taken over (0: no bar)
  double time_ratio = kNaN;  ///< median time / (path length / V_max)
  double path_ratio = kNaN;  ///< median robot path / object path
};

struct EfficiencyTable {
  std::string title = "efficiency of the delivered trials";
  std::vector<EfficiencyCell> cells;
  /// A dashed line on the time panel (the target: <= 1.3 x L / V_max); NaN: none.
  double time_target = 1.3;
};

/// InputError when a cell has a negative count, a non-finite width, or a
/// delivered cell with a ratio that is not finite and positive.
FigureFiles writeEfficiencyChart(const std::filesystem::path& stem, const EfficiencyTable& table);

}  // namespace cp::plots
