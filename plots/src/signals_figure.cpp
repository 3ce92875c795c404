#include "plots/signals_figure.hpp"

#include <cmath>

#include "figure_stream.hpp"
#include "series.hpp"
#include "trace_columns.hpp"

namespace cp::plots {

namespace {
using namespace detail;
const Margins kMargins{6.5, 12.0, 4.4, 2.4};
}  // namespace

FigureFiles writeSignalsFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace,
                               const SignalsOptions& options) {
  const std::vector<double> t = relativeTimes(trace);
  RangeBuilder tr;
  tr.add(t);
  const Range time = tr.padded(0.0, {0.0, 1.0});

  SeriesPanel speed{{options.title + ": speed", "t [s]", "speed [m/s]"}, {}, std::nullopt, time, {}, true};
  speed.series.push_back({"|u| commanded", t, commandedSpeeds(trace), kBlue});
  if (std::isfinite(options.v_max))
    speed.series.push_back({"V (Eq. 7)", t, modulatedSpeeds(trace, options.v_max), kRed, 2, 1.5});

  SeriesPanel angles{{"object movement error", "t [s]", "angle [rad]"}, {}, std::nullopt, time, {}};
  angles.series.push_back({"#gg", t, column(trace, &TelemetryRow::gamma), kOrange, 1, 1.5});
  angles.series.push_back({"#gm#d#gg#u", t, column(trace, &TelemetryRow::mu_gamma), kPurple, 1, 2.5});

  SeriesPanel activation{{"push activation", "t [s]", "#gq#dpush#u [-]"}, {}, Range{-0.05, 1.05}, time, {}};
  activation.series.push_back({"#gq#dpush#u", t, column(trace, &TelemetryRow::psi_push), kGreen});

  return writeFigure(stem, {1000, 900}, [&](plstream& pls) {
    const auto cells = gridCells(3, 1);
    const Margins m = withLegendRoom(kMargins, {&speed, &angles, &activation});
    drawSeriesPanel(pls, cells[0], m, speed);
    drawSeriesPanel(pls, cells[1], m, angles);
    drawSeriesPanel(pls, cells[2], m, activation);
  });
}

}  // namespace cp::plots
