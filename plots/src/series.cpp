#include "series.hpp"

#include <algorithm>
#include <cmath>

#include "figure_stream.hpp"
#include "legend.hpp"

namespace cp::plots::detail {

void drawBrokenLine(plstream& pls, std::span<const double> x, std::span<const double> y) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<PLFLT> xs, ys;
  const auto flush = [&] {
    if (xs.size() >= 2) pls.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    xs.clear();
    ys.clear();
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    } else {
      flush();
    }
  }
  flush();
}

namespace {
std::vector<LegendEntry> legendOf(const SeriesPanel& panel) {
  std::vector<LegendEntry> legend;
  for (const Series& s : panel.series)
    legend.push_back({s.label, LegendEntry::Kind::Line, s.ink, s.line_style, s.line_width, {}});
  return legend;
}
}  // namespace

Margins withLegendRoom(Margins margins, std::initializer_list<const SeriesPanel*> panels) {
  for (const SeriesPanel* p : panels) margins.right = std::max(margins.right, legendWidthChars(legendOf(*p)) + 0.5);
  return margins;
}

void drawSeriesPanel(plstream& pls, const Cell& cell, const Margins& margins, const SeriesPanel& panel,
                     std::span<const Band> bands, const std::vector<LegendEntry>& extra_legend) {
  RangeBuilder xr, yr;
  bool any = false;
  for (const Series& s : panel.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
        any = true;
      }
  }
  if (panel.include_zero && any) yr.add(0.0);
  const Range x = panel.x_range ? *panel.x_range : xr.padded(0.0, {0.0, 1.0});
  const Range y = panel.y_range ? *panel.y_range : yr.padded(0.08, {-1.0, 1.0});
  std::vector<LegendEntry> legend = legendOf(panel);
  legend.insert(legend.end(), extra_legend.begin(), extra_legend.end());
  placePanel(pls, cell, withLegendRoom(margins, {&panel}), x, y);
  for (const Band& b : bands) {
    const PLFLT bx[4] = {std::max(b.x0, x.lo), std::min(b.x1, x.hi), std::min(b.x1, x.hi), std::max(b.x0, x.lo)};
    const PLFLT by[4] = {y.lo, y.lo, y.hi, y.hi};
    if (bx[1] <= bx[0]) continue;
    pls.col0(b.ink);
    pls.fill(4, bx, by);
  }
  drawFrame(pls, panel.text, panel.frame);
  for (const Series& s : panel.series) {
    pls.col0(s.ink);
    pls.lsty(s.line_style);
    pls.width(s.line_width);
    drawBrokenLine(pls, s.x, s.y);
  }
  pls.lsty(1);
  pls.width(1.0);
  if (!any) noteInPanel(pls, "no samples");
  drawLegend(pls, legend);
}

}  // namespace cp::plots::detail
