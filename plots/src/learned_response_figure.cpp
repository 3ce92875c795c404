#include "plots/learned_response_figure.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "figure_stream.hpp"
#include "series.hpp"
#include "trace_columns.hpp"

namespace cp::plots {

namespace {
using namespace detail;
const Margins kMargins{6.5, 12.0, 4.4, 2.4};
constexpr double kDeg = 180.0 / kPi;

/// An axis series wraps at +-90 deg: a jump of more than 90 deg between two
/// samples is the same line seen from the other end, so the polyline breaks
/// there instead of drawing a vertical stroke across the panel.
std::vector<double> breakAtWraps(std::vector<double> deg) {
  for (std::size_t i = 1; i < deg.size(); ++i)
    if (std::isfinite(deg[i]) && std::isfinite(deg[i - 1]) && std::abs(deg[i] - deg[i - 1]) > 90.0) deg[i - 1] = kNaN;
  return deg;
}
}  // namespace

double axisDegrees(double axis_rad) {
  if (!std::isfinite(axis_rad)) return kNaN;
  // wrapAngle of the doubled angle, halved: the line's angle in (-pi/2, pi/2].
  return 0.5 * wrapAngle(2.0 * axis_rad) * kDeg;
}

std::vector<double> learnedWorldAxisDegrees(std::span<const TelemetryRow> trace) {
  std::vector<double> out;
  out.reserve(trace.size());
  for (const TelemetryRow& r : trace) out.push_back(axisDegrees(r.object_yaw + r.learned_axis));
  return out;
}

std::vector<double> learnedAxisErrorDegrees(std::span<const TelemetryRow> trace, double true_axis_body) {
  std::vector<double> out;
  out.reserve(trace.size());
  for (const TelemetryRow& r : trace) out.push_back(axisDegrees(r.learned_axis - true_axis_body));
  return out;
}

FigureFiles writeLearnedResponseFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace,
                                       const LearnedResponseOptions& options) {
  const std::vector<double> t = relativeTimes(trace);
  const Range time = timeSpan(t);
  const bool truth = std::isfinite(options.true_axis_body);

  SeriesPanel axes{{"rolling axis, world frame", "t [s]", "axis [deg]"}, {}, Range{-95.0, 95.0}, time, {}};
  axes.series.push_back({"learned", t, breakAtWraps(learnedWorldAxisDegrees(trace)), kBlue});
  if (truth) {
    std::vector<double> true_world;
    true_world.reserve(trace.size());
    for (const TelemetryRow& r : trace) true_world.push_back(axisDegrees(r.object_yaw + options.true_axis_body));
    axes.series.push_back({"true", t, breakAtWraps(std::move(true_world)), kRed, 2, 1.5});
  }

  SeriesPanel error{{"learned axis off the true one", "t [s]", "error [deg]"}, {}, Range{-95.0, 95.0}, time, {}};
  if (truth)
    error.series.push_back(
        {"learned - true", t, breakAtWraps(learnedAxisErrorDegrees(trace, options.true_axis_body)), kOrange});

  SeriesPanel verdict{{"the verdict", "t [s]", "[-]"}, {}, Range{-0.05, 1.05}, time, {}};
  verdict.series.push_back({"consistency", t, column(trace, &TelemetryRow::learned_consistency), kPurple});
  verdict.series.push_back({"rail (1) or not (0)", t, column(trace, &TelemetryRow::learned_rail), kGreen, 2, 1.5});

  const PageSize page{pageWidthFor(1000, options.title), 900};
  return writeFigure(stem, page, [&](plstream& pls) {
    drawPageTitle(pls, options.title);
    const auto cells = gridCells(3, 1, belowPageTitle(page.height_px));
    const Margins m = withLegendRoom(kMargins, {&axes, &error, &verdict});
    drawSeriesPanel(pls, cells[0], m, axes);
    drawSeriesPanel(pls, cells[1], m, error);
    drawSeriesPanel(pls, cells[2], m, verdict);
  });
}

}  // namespace cp::plots
