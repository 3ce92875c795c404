#pragma once
// A success-rate heat map over two binned properties (eval: an object's
// rolling-axis angle x its friction ratio): each cell coloured by its rate
// (red 0 % to green 100 %), its rate and trial count written in it; cells
// without trials grey.
#include <string>
#include <vector>

#include "plots/figure_files.hpp"

namespace cp::plots {

struct HeatMap {
  std::string title;
  std::string x_label, y_label;  ///< PLplot text, with units
  std::vector<double> x_edges;   ///< bin edges along x, increasing (bins = edges - 1)
  std::vector<double> y_edges;   ///< likewise along y
  /// Row-major counts: cell (ix, iy) at iy * (x bins) + ix.
  std::vector<int> trials, successes;
};

/// InputError when the edges are not increasing (at least two each), the
/// counts' sizes do not match the bins, or a cell has successes > trials or
/// a negative count.
FigureFiles writeHeatMap(const std::filesystem::path& stem, const HeatMap& map);

}  // namespace cp::plots
