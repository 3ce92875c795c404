#include "plots/binned_rate_chart.hpp"

#include <algorithm>
#include <cstdio>

#include "bars.hpp"
#include "core/errors.hpp"
#include "figure_stream.hpp"
#include "legend.hpp"
#include "panel.hpp"

namespace cp::plots {

namespace {
using namespace detail;

constexpr double kGroupWidth = 0.8;  // of the unit spacing between bins

void requireShape(const BinnedRates& c) {
  const std::size_t bins = c.bin_labels.size(), series = c.series.size();
  bool ok = c.trials.size() == series && c.successes.size() == series;
  for (std::size_t s = 0; ok && s < series; ++s) {
    ok = c.trials[s].size() == bins && c.successes[s].size() == bins;
    for (std::size_t b = 0; ok && b < bins; ++b)
      ok = c.trials[s][b] >= 0 && c.successes[s][b] >= 0 && c.successes[s][b] <= c.trials[s][b];
  }
  if (!ok)
    throw InputError("binned rate chart (" + c.title + "): the counts must be " + std::to_string(series) +
                     " series x " + std::to_string(bins) + " bins, each with 0 <= successes <= trials");
}

}  // namespace

FigureFiles writeBinnedRateChart(const std::filesystem::path& stem, const BinnedRates& chart) {
  requireShape(chart);
  const int bins = std::max<int>(1, static_cast<int>(chart.bin_labels.size()));
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < chart.series.size(); ++i)
    legend.push_back({chart.series[i], LegendEntry::Kind::Box, seriesInk(i)});
  const Margins margins{6.5, std::max(4.0, legendWidthChars(legend) + 0.5), 4.4, 2.4};
  const int bar_px = 34 * std::max<int>(1, static_cast<int>(chart.series.size()));
  const PageSize page{static_cast<int>(std::max(130, bar_px + 30) * bins + (margins.left + margins.right) * kCharPx),
                      520};

  return writeFigure(stem, page, [&](plstream& pls) {
    pls.slabelfunc(&categoryLabels, const_cast<std::vector<std::string>*>(&chart.bin_labels));
    placePanel(pls, gridCells(1, 1)[0], margins, {0.5, bins + 0.5}, {0.0, 118.0});
    drawFrame(pls, {chart.title, chart.x_label, "success rate [%]"},
              {.grid = true, .custom_x_labels = true, .x_tick = 1.0, .x_subticks = 1});
    pls.slabelfunc(nullptr, nullptr);
    const double bar = kGroupWidth / static_cast<double>(std::max<std::size_t>(1, chart.series.size()));
    bool any = false;
    for (std::size_t s = 0; s < chart.series.size(); ++s)
      for (std::size_t b = 0; b < chart.bin_labels.size(); ++b) {
        const int n = chart.trials[s][b];
        const double x0 = 1.0 + static_cast<double>(b) - 0.5 * kGroupWidth + bar * static_cast<double>(s);
        const double left = x0 + 0.06 * bar, right = x0 + 0.94 * bar;
        char text[32];
        double top = 0.0;
        if (n > 0) {
          any = true;
          top = 100.0 * chart.successes[s][b] / n;
          pls.col0(seriesInk(s));
          fillBar(pls, left, right, 0.0, top);
          std::snprintf(text, sizeof text, "%.0f", top);
        } else {
          std::snprintf(text, sizeof text, "-");
        }
        // The rate over its bar ("-": no trials in the bin).
        pls.col0(kBlack);
        setTextSize(pls, 0.7);
        pls.ptex(0.5 * (left + right), top + 2.0, 1.0, 0.0, 0.5, text);
        setTextSize(pls, 1.0);
      }
    // Trials per bin (the first series'; a sweep runs every controller on the same objects).
    for (std::size_t b = 0; b < chart.bin_labels.size() && !chart.series.empty(); ++b) {
      char text[32];
      std::snprintf(text, sizeof text, "n = %d", chart.trials[0][b]);
      setTextSize(pls, 0.75);
      pls.col0(kBlack);
      pls.ptex(1.0 + static_cast<double>(b), 112.0, 1.0, 0.0, 0.5, text);
      setTextSize(pls, 1.0);
    }
    if (!any) noteInPanel(pls, "no trials");
    drawLegend(pls, legend);
  });
}

}  // namespace cp::plots
