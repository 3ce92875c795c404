#pragma once
// Success rate against one binned property (eval: an object's mass, floor
// friction, centre-of-mass offset): per bin a bar per series (controller),
// each with its rate on top, and the bin's trial count under the axis.
#include <string>
#include <vector>

#include "plots/figure_files.hpp"

namespace cp::plots {

struct BinnedRates {
  std::string title;
  std::string x_label;                  ///< PLplot text, with units
  std::vector<std::string> bin_labels;  ///< one per bin ("0.1-0.3")
  std::vector<std::string> series;      ///< one per bar of a bin (controllers)
  /// [series][bin] counts.
  std::vector<std::vector<int>> trials, successes;
};

/// InputError when the counts' shapes do not match series x bins, or a
/// count is negative or successes exceed trials.
FigureFiles writeBinnedRateChart(const std::filesystem::path& stem, const BinnedRates& chart);

}  // namespace cp::plots
