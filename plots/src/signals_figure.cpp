#include "plots/signals_figure.hpp"

#include <algorithm>
#include <cmath>

#include "figure_stream.hpp"
#include "series.hpp"
#include "trace_columns.hpp"

namespace cp::plots {

namespace {
using namespace detail;
const Margins kMargins{6.5, 12.0, 4.4, 2.4};

Ink phaseInk(const std::string& state) {
  if (state == "approach") return kApproachShade;
  if (state == "push") return kPushShade;
  if (state == "relocate") return kRelocateShade;
  return kBackground;
}

/// The runs of approach, push and relocate ticks, from a tick's time to the next's.
std::vector<Band> phaseBands(std::span<const TelemetryRow> trace, const std::vector<double>& t) {
  std::vector<Band> bands;
  for (std::size_t i = 0; i + 1 < trace.size(); ++i) {
    const Ink ink = phaseInk(trace[i].state);
    if (ink == kBackground || !std::isfinite(t[i]) || !std::isfinite(t[i + 1])) continue;
    if (!bands.empty() && bands.back().ink == ink && std::abs(bands.back().x1 - t[i]) < 1e-9)
      bands.back().x1 = t[i + 1];
    else
      bands.push_back({t[i], t[i + 1], ink});
  }
  return bands;
}

std::vector<LegendEntry> phaseLegend(const std::vector<Band>& bands) {
  std::vector<LegendEntry> legend;
  const std::pair<Ink, const char*> phases[] = {
      {kApproachShade, "approach"}, {kPushShade, "push"}, {kRelocateShade, "relocate"}};
  for (const auto& [ink, name] : phases)
    if (std::any_of(bands.begin(), bands.end(), [ink](const Band& b) { return b.ink == ink; }))
      legend.push_back({std::string("phase: ") + name, LegendEntry::Kind::Box, ink});
  return legend;
}
}  // namespace

FigureFiles writeSignalsFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace,
                               const SignalsOptions& options) {
  const std::vector<double> t = relativeTimes(trace);
  const Range time = timeSpan(t);

  SeriesPanel speed{{"commanded speed", "t [s]", "speed [m/s]"}, {}, std::nullopt, time, {}, true};
  speed.series.push_back({"|u| commanded", t, commandedSpeeds(trace), kBlue});
  if (std::isfinite(options.v_max))
    speed.series.push_back({"V (Eq. 7)", t, modulatedSpeeds(trace, options.v_max), kRed, 2, 1.5});

  SeriesPanel angles{{"object movement error", "t [s]", "angle [rad]"}, {}, std::nullopt, time, {}};
  angles.series.push_back({"#gg", t, column(trace, &TelemetryRow::gamma), kOrange, 1, 1.5});
  angles.series.push_back({"#gm#d#gg#u", t, column(trace, &TelemetryRow::mu_gamma), kPurple, 1, 2.5});

  SeriesPanel activation{{"push activation", "t [s]", "#gq#dpush#u [-]"}, {}, Range{-0.05, 1.05}, time, {}};
  activation.series.push_back({"#gq#dpush#u", t, column(trace, &TelemetryRow::psi_push), kGreen});

  // The skill's phases shaded behind every panel, named in the top one's legend.
  const std::vector<Band> bands = phaseBands(trace, t);
  const std::vector<LegendEntry> phases = phaseLegend(bands);

  const PageSize page{pageWidthFor(1000, options.title), 900};
  return writeFigure(stem, page, [&](plstream& pls) {
    drawPageTitle(pls, options.title);
    const auto cells = gridCells(3, 1, belowPageTitle(page.height_px));
    Margins m = withLegendRoom(kMargins, {&speed, &angles, &activation});
    m.right = std::max(m.right, legendWidthChars(phases) + 0.5);
    drawSeriesPanel(pls, cells[0], m, speed, bands, phases);
    drawSeriesPanel(pls, cells[1], m, angles, bands);
    drawSeriesPanel(pls, cells[2], m, activation, bands);
  });
}

}  // namespace cp::plots
