#include "plots/success_rate_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "bars.hpp"
#include "figure_stream.hpp"
#include "legend.hpp"
#include "panel.hpp"

namespace cp::plots {

namespace {
using namespace detail;

constexpr double kGroupWidth = 0.75;  // of the unit spacing between widths

struct Layout {
  std::vector<std::string> paths;  ///< bars, in order of first appearance
  std::vector<double> widths;      ///< groups, wide to narrow as in Table I
  std::size_t pathIndex(const std::string& p) const { return indexOf(paths, p); }
  std::size_t widthIndex(double w) const { return indexOf(widths, w); }
};

Layout layoutOf(const SuccessTable& table) {
  Layout l;
  for (const SuccessCell& c : table.cells) {
    if (c.trials < 0 || c.successes < 0 || c.successes > c.trials || !std::isfinite(c.width))
      throw InputError("success rate chart (" + table.controller + "): cell " + c.path + ", w = " +
                       std::to_string(c.width) + ": " + std::to_string(c.successes) + " successes of " +
                       std::to_string(c.trials) + " trials");
    addOnce(l.paths, c.path);
    addOnce(l.widths, c.width);
  }
  std::sort(l.widths.rbegin(), l.widths.rend());
  return l;
}

}  // namespace

FigureFiles writeSuccessRateChart(const std::filesystem::path& stem, const SuccessTable& table) {
  const Layout l = layoutOf(table);
  int min_trials = -1, max_trials = 0;
  for (const SuccessCell& c : table.cells) {
    min_trials = min_trials < 0 ? c.trials : std::min(min_trials, c.trials);
    max_trials = std::max(max_trials, c.trials);
  }
  char title[200];
  if (min_trials == max_trials)
    std::snprintf(title, sizeof title, "%s: success rate, %d trials per cell (Table I protocol)",
                  table.controller.c_str(), max_trials);
  else
    std::snprintf(title, sizeof title, "%s: success rate, %d to %d trials per cell (Table I protocol)",
                  table.controller.c_str(), std::max(0, min_trials), max_trials);
  const int groups = std::max<int>(1, static_cast<int>(l.widths.size()));
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < l.paths.size(); ++i)
    legend.push_back({l.paths[i] + " path", LegendEntry::Kind::Box, seriesInk(i)});
  for (const SuccessCell& c : table.cells)
    if (std::isfinite(c.reference_percent)) {
      legend.push_back({table.reference_label, LegendEntry::Kind::Line, kBlack, 1, 3.0, {}});
      break;
    }
  const Margins margins{6.5, std::max(4.0, legendWidthChars(legend) + 0.5), 4.4, 1.2};
  const double side_px = (margins.left + margins.right) * kCharPx;
  // A group is kGroupPx wide; the page is at least wide enough for the
  // title, and a sweep of a cell or two keeps groups of that width centred
  // in it rather than one bar stretched over the page.
  constexpr double kGroupPx = 170.0;
  const PageSize page{pageWidthFor(static_cast<int>(kGroupPx * groups + side_px), title), 520};
  const double span = std::max<double>(groups, (page.width_px - side_px) / kGroupPx);
  const Range x_range{0.5 * (groups + 1) - 0.5 * span, 0.5 * (groups + 1) + 0.5 * span};

  return writeFigure(stem, page, [&](plstream& pls) {
    drawPageTitle(pls, title);
    std::vector<std::string> labels;
    for (double w : l.widths) labels.push_back(widthText(w));
    pls.slabelfunc(&categoryLabels, &labels);
    placePanel(pls, gridCells(1, 1, belowPageTitle(page.height_px))[0], margins, x_range, {0.0, 112.0});
    drawFrame(pls, {"", "corridor width w [m]", "success rate [%]"},
              {.grid = true, .custom_x_labels = true, .x_tick = 1.0, .x_subticks = 1});
    pls.slabelfunc(nullptr, nullptr);

    const double bar = kGroupWidth / std::max<std::size_t>(1, l.paths.size());
    for (const SuccessCell& c : table.cells) {
      const double centre = 1.0 + static_cast<double>(l.widthIndex(c.width));
      const double x0 = centre - 0.5 * kGroupWidth + bar * static_cast<double>(l.pathIndex(c.path));
      const double left = x0 + 0.05 * bar, right = x0 + 0.95 * bar;
      if (c.trials > 0) {
        const double percent = 100.0 * c.successes / c.trials;
        pls.col0(seriesInk(l.pathIndex(c.path)));
        fillBar(pls, left, right, 0.0, percent);
        // The rate inside the top of its bar (white), above a short one.
        char text[32];
        std::snprintf(text, sizeof text, "%.0f%%", percent);
        const bool inside = percent >= 12.0;
        pls.col0(inside ? kBackground : kBlack);
        setTextSize(pls, 0.85);
        pls.ptex(0.5 * (left + right), inside ? percent - 5.0 : percent + 2.0, 1.0, 0.0, 0.5, text);
        setTextSize(pls, 1.0);
      }
      if (std::isfinite(c.reference_percent)) {
        const PLFLT rx[2] = {left, right}, ry[2] = {c.reference_percent, c.reference_percent};
        pls.col0(kBlack);
        pls.width(3.0);
        pls.line(2, rx, ry);
        pls.width(1.0);
      }
    }
    if (table.cells.empty()) noteInPanel(pls, "no trials");
    drawLegend(pls, legend);
  });
}

}  // namespace cp::plots
