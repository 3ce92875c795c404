#pragma once
// Pieces of the bar charts (Table I, efficiency): a filled bar with its
// outline, and category labels on x from a list of strings.
#include <plplot/plstream.h>

#include <string>
#include <vector>

namespace cp::plots::detail {

/// Fills [x0, x1] x [y0, y1] in the current colour and outlines it in black.
void fillBar(plstream& pls, double x0, double x1, double y0, double y1);

/// A PLplot label function (plslabelfunc) for categories at x = 1, 2, ...:
/// `data` is a `const std::vector<std::string>*`, one label per category;
/// other tick positions stay blank.
void categoryLabels(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data);

/// Where `v` is in `list` (a width within 1e-6), list.size() when it is not:
/// the charts' categories, kept in order of first appearance.
std::size_t indexOf(const std::vector<std::string>& list, const std::string& v);
std::size_t indexOf(const std::vector<double>& list, double v);

/// Appends `v` to `list` unless it is there already (indexOf).
template <typename T>
void addOnce(std::vector<T>& list, const T& v) {
  if (indexOf(list, v) == list.size()) list.push_back(v);
}

/// A width as Table I writes it: 1.0 rather than 1, 1.25 stays 1.25.
std::string widthText(double w);

}  // namespace cp::plots::detail
