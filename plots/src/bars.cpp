#include "bars.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure_stream.hpp"

namespace cp::plots::detail {

void fillBar(plstream& pls, double x0, double x1, double y0, double y1) {
  const PLFLT x[4] = {x0, x1, x1, x0}, y[4] = {y0, y0, y1, y1};
  pls.fill(4, x, y);
  pls.col0(kBlack);
  pls.width(0.8);
  const PLFLT xo[5] = {x0, x1, x1, x0, x0}, yo[5] = {y0, y0, y1, y1, y0};
  pls.line(5, xo, yo);
}

void categoryLabels(PLINT /*axis*/, PLFLT value, char* label, PLINT length, PLPointer data) {
  const auto* names = static_cast<const std::vector<std::string>*>(data);
  const long k = std::lround(value) - 1;
  const bool on_category =
      k >= 0 && k < static_cast<long>(names->size()) && std::abs(value - static_cast<double>(std::lround(value))) < 1e-6;
  std::snprintf(label, static_cast<std::size_t>(length), "%s",
                on_category ? (*names)[static_cast<std::size_t>(k)].c_str() : "");
}

std::size_t indexOf(const std::vector<std::string>& list, const std::string& v) {
  return static_cast<std::size_t>(std::find(list.begin(), list.end(), v) - list.begin());
}

std::size_t indexOf(const std::vector<double>& list, double v) {
  return static_cast<std::size_t>(
      std::find_if(list.begin(), list.end(), [v](double x) { return std::abs(x - v) < 1e-6; }) - list.begin());
}

std::string widthText(double w) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(w * 10 - std::round(w * 10)) < 1e-9 ? "%.1f" : "%g", w);
  return buf;
}

}  // namespace cp::plots::detail
