#include "plots/activation_figure.hpp"

#include <cmath>
#include <cstdio>

#include "control/adaptation.hpp"
#include "core/angles.hpp"
#include "figure_stream.hpp"
#include "series.hpp"

namespace cp::plots {

namespace {
using namespace detail;

// x labels at multiples of pi/2 written as the paper does: 0, pi/2, pi, ...
void piLabels(PLINT /*axis*/, PLFLT value, char* label, PLINT length, PLPointer /*data*/) {
  const long k = std::lround(value / (0.5 * kPi));
  const char* text = "";
  switch (k) {
    case 0: text = "0"; break;
    case 1: text = "#gp/2"; break;
    case 2: text = "#gp"; break;
    case 3: text = "3#gp/2"; break;
    case 4: text = "2#gp"; break;
    default: break;
  }
  std::snprintf(label, static_cast<std::size_t>(length), "%s", text);
}
}  // namespace

std::vector<std::size_t> activationSnapshots(std::span<const TelemetryRow> trace, std::size_t count) {
  std::vector<std::size_t> valid;
  for (std::size_t i = 0; i < trace.size(); ++i)
    if (std::isfinite(trace[i].t) && std::isfinite(trace[i].mu_alpha) && std::isfinite(trace[i].sigma_alpha) &&
        trace[i].sigma_alpha > 0.0)
      valid.push_back(i);
  if (valid.empty() || count == 0) return {};
  // Once the skill stops adapting (the push ended) the state stays frozen;
  // the last moment is the last change, not the end of the recording.
  std::size_t last = valid.size() - 1;
  while (last > 0 && trace[valid[last]].mu_alpha == trace[valid[last - 1]].mu_alpha &&
         trace[valid[last]].sigma_alpha == trace[valid[last - 1]].sigma_alpha)
    --last;
  if (last > 0) valid.resize(last + 1);
  if (valid.size() <= count) return valid;
  std::vector<std::size_t> picks;
  for (std::size_t k = 0; k < count; ++k)
    picks.push_back(valid[count == 1 ? valid.size() - 1 : (valid.size() - 1) * k / (count - 1)]);
  return picks;
}

FigureFiles writeActivationFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace) {
  SeriesPanel panel{{"push activation over time (Fig. 7, right)", "#ga [rad]", "#gq#dpush#u(#ga) [-]"},
                    {},
                    Range{-0.02, 1.05},
                    Range{0.0, 2.0 * kPi},
                    {.grid = true, .custom_x_labels = true, .x_tick = 0.5 * kPi, .x_subticks = 2}};
  const std::vector<std::size_t> picks = activationSnapshots(trace);
  double t0 = kNaN;
  for (const TelemetryRow& r : trace)
    if (std::isfinite(r.t)) {
      t0 = r.t;
      break;
    }
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const TelemetryRow& r = trace[picks[k]];
    Series s;
    char label[160];
    std::snprintf(label, sizeof label, "t#d%zu#u = %.1f s: #gm#d#ga#u = %.2f, #gs#d#ga#u = %.2f rad", k + 1,
                  r.t - t0, wrapAngle(r.mu_alpha - kPi) + kPi, r.sigma_alpha);
    s.label = label;
    s.ink = seriesInk(k);
    for (int j = 0; j <= 360; ++j) {
      const double alpha = 2.0 * kPi * j / 360.0;
      s.x.push_back(alpha);
      s.y.push_back(control::pushActivation(alpha, r.mu_alpha, r.sigma_alpha));
    }
    panel.series.push_back(std::move(s));
  }
  return writeFigure(stem, {1100, 560}, [&](plstream& pls) {
    pls.slabelfunc(&piLabels, nullptr);
    drawSeriesPanel(pls, gridCells(1, 1)[0], {6.5, 21.0, 4.4, 2.4}, panel);
    pls.slabelfunc(nullptr, nullptr);
  });
}

}  // namespace cp::plots
