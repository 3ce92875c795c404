#include "plots/efficiency_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bars.hpp"
#include "core/errors.hpp"
#include "figure_stream.hpp"
#include "legend.hpp"
#include "panel.hpp"

namespace cp::plots {

namespace {
using namespace detail;

constexpr double kGroupWidth = 0.8;  // of the unit spacing between cells

struct Layout {
  std::vector<std::string> controllers;                ///< bars, in order of first appearance
  std::vector<std::pair<std::string, double>> groups;  ///< (path, width): paths in order, wide to narrow
  std::size_t controllerIndex(const std::string& c) const { return indexOf(controllers, c); }
  std::size_t groupIndex(const std::string& p, double w) const {
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (groups[i].first == p && std::abs(groups[i].second - w) < 1e-6) return i;
    return groups.size();
  }
};

bool usable(double ratio) { return std::isfinite(ratio) && ratio > 0.0; }

Layout layoutOf(const EfficiencyTable& table) {
  Layout l;
  std::vector<std::string> paths;
  for (const EfficiencyCell& c : table.cells) {
    if (c.delivered < 0 || !std::isfinite(c.width) ||
        (c.delivered > 0 && (!usable(c.time_ratio) || !usable(c.path_ratio))))
      throw InputError("efficiency chart: cell " + c.controller + ", " + c.path + ", w = " + std::to_string(c.width) +
                       ": " + std::to_string(c.delivered) + " delivered, time ratio " + std::to_string(c.time_ratio) +
                       ", path ratio " + std::to_string(c.path_ratio));
    addOnce(l.controllers, c.controller);
    addOnce(paths, c.path);
    if (l.groupIndex(c.path, c.width) == l.groups.size()) l.groups.emplace_back(c.path, c.width);
  }
  std::stable_sort(l.groups.begin(), l.groups.end(), [&](const auto& a, const auto& b) {
    const std::size_t pa = indexOf(paths, a.first), pb = indexOf(paths, b.first);
    return pa != pb ? pa < pb : a.second > b.second;
  });
  return l;
}

/// One panel: a bar per controller in each cell, its value on top.
void drawRatioPanel(plstream& pls, const Cell& cell, const Margins& margins, const Range& x_range, const Layout& l,
                    const EfficiencyTable& table, bool time, const std::vector<LegendEntry>& legend) {
  RangeBuilder range;
  range.add(1.0);
  for (const EfficiencyCell& c : table.cells)
    if (c.delivered > 0) range.add(time ? c.time_ratio : c.path_ratio);
  if (time && std::isfinite(table.time_target)) range.add(table.time_target);
  const double y_hi = range.empty() ? 2.0 : 1.15 * range.padded(0.0).hi;
  std::vector<std::string> labels;
  for (const auto& [path, width] : l.groups) labels.push_back(path + " " + widthText(width));
  pls.slabelfunc(&categoryLabels, &labels);
  placePanel(pls, cell, margins, x_range, {0.0, y_hi});
  drawFrame(pls,
            {"", "path, corridor width w [m]",
             time ? "time / (path length / V#dmax#u)" : "robot path / object path"},
            {.grid = true, .custom_x_labels = true, .x_tick = 1.0, .x_subticks = 1});
  pls.slabelfunc(nullptr, nullptr);

  // The ideal (1) and the target, across the panel (drawn after the bars).
  auto across = [&](double y, PLINT style) {
    const PLFLT x[2] = {x_range.lo, x_range.hi}, yy[2] = {y, y};
    pls.col0(kBlack);
    pls.lsty(style);
    pls.width(1.5);
    pls.line(2, x, yy);
    pls.lsty(1);
    pls.width(1.0);
  };
  const double bar = kGroupWidth / std::max<std::size_t>(1, l.controllers.size());
  for (const EfficiencyCell& c : table.cells) {
    const double centre = 1.0 + static_cast<double>(l.groupIndex(c.path, c.width));
    const double x0 = centre - 0.5 * kGroupWidth + bar * static_cast<double>(l.controllerIndex(c.controller));
    const double left = x0 + 0.06 * bar, right = x0 + 0.94 * bar, mid = 0.5 * (left + right);
    setTextSize(pls, 0.7);
    if (c.delivered == 0) {
      pls.col0(kBlack);
      setTextSize(pls, 1.0);
      pls.ptex(mid, 0.03 * y_hi, 1.0, 0.0, 0.5, "-");  // nothing delivered: no median
    } else {
      const double v = time ? c.time_ratio : c.path_ratio;
      pls.col0(seriesInk(l.controllerIndex(c.controller)));
      fillBar(pls, left, right, 0.0, v);
      char text[32];
      std::snprintf(text, sizeof text, "%.2f", v);
      pls.col0(kBlack);
      pls.ptex(mid, v + 0.02 * y_hi, 1.0, 0.0, 0.5, text);
    }
    setTextSize(pls, 1.0);
  }
  // Over the bars, so a bar below the ideal or the target shows it.
  across(1.0, 1);
  if (time && std::isfinite(table.time_target)) across(table.time_target, 2);
  if (table.cells.empty()) noteInPanel(pls, "no trials");
  if (time) drawLegend(pls, legend);
}
}  // namespace

FigureFiles writeEfficiencyChart(const std::filesystem::path& stem, const EfficiencyTable& table) {
  const Layout l = layoutOf(table);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < l.controllers.size(); ++i)
    legend.push_back({l.controllers[i], LegendEntry::Kind::Box, seriesInk(i)});
  legend.push_back({"ideal (1)", LegendEntry::Kind::Line, kBlack, 1, 1.5, {}});
  if (std::isfinite(table.time_target)) {
    char text[48];
    std::snprintf(text, sizeof text, "target (%.2g)", table.time_target);
    legend.push_back({text, LegendEntry::Kind::Line, kBlack, 2, 1.5, {}});
  }
  const Margins margins{6.5, std::max(4.0, legendWidthChars(legend) + 0.5), 4.4, 1.2};
  const int groups = std::max<int>(1, static_cast<int>(l.groups.size()));
  const int bars = std::max<int>(1, static_cast<int>(l.controllers.size()));
  const double side_px = (margins.left + margins.right) * kCharPx;
  // The title sets the least width (it is never cut); cells keep their
  // width, centred, when the page is wider than they need.
  const double group_px = std::max(110, 28 * bars + 40);
  const PageSize page{pageWidthFor(static_cast<int>(group_px * groups + side_px), table.title), 820};
  const double span = std::max<double>(groups, (page.width_px - side_px) / group_px);
  const Range x_range{0.5 * (groups + 1) - 0.5 * span, 0.5 * (groups + 1) + 0.5 * span};
  return writeFigure(stem, page, [&](plstream& pls) {
    drawPageTitle(pls, table.title);
    const std::vector<Cell> cells = gridCells(2, 1, belowPageTitle(page.height_px));
    drawRatioPanel(pls, cells[0], margins, x_range, l, table, true, legend);
    drawRatioPanel(pls, cells[1], margins, x_range, l, table, false, legend);
  });
}

}  // namespace cp::plots
