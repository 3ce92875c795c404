#include "plots/compensation_figure.hpp"

#include <algorithm>

#include "figure_stream.hpp"
#include "series.hpp"
#include "trace_columns.hpp"
#include "trajectory_panel.hpp"

namespace cp::plots {

namespace {
using namespace detail;
constexpr int kPageWidthPx = 1600;
constexpr int kSignalsHeightPx = 340;
}  // namespace

FigureFiles writeCompensationFigure(const std::filesystem::path& stem, const Corridor& corridor,
                                    std::span<const TelemetryRow> with_compensation,
                                    std::span<const TelemetryRow> without_compensation, double v_max) {
  TrajectoryPanel with, without;
  with.title = "with compensation (Eq. 6)";
  without.title = "without compensation";
  with.corridor = without.corridor = corridor;
  with.trace = with_compensation;
  without.trace = without_compensation;
  with.goal = without.goal = corridor.path().empty() ? std::nullopt : std::optional<Vec2>(corridor.path().back());

  const std::vector<double> t_with = relativeTimes(with_compensation), t_without = relativeTimes(without_compensation);
  RangeBuilder tr;
  tr.add(t_with);
  tr.add(t_without);
  const Range time = tr.padded(0.0, {0.0, 1.0});
  SeriesPanel gamma{{"object movement error", "t [s]", "#gg [rad]"}, {}, std::nullopt, time, {}};
  gamma.series.push_back({"#gg with", t_with, column(with_compensation, &TelemetryRow::gamma), kBlue});
  gamma.series.push_back({"#gg without", t_without, column(without_compensation, &TelemetryRow::gamma), kOrange});
  SeriesPanel speed{{"speed (Eq. 7)", "t [s]", "speed [m/s]"}, {}, std::nullopt, time, {}, true};
  speed.series.push_back({"|u| with", t_with, commandedSpeeds(with_compensation), kBlue});
  speed.series.push_back({"|u| without", t_without, commandedSpeeds(without_compensation), kOrange});
  if (std::isfinite(v_max))
    speed.series.push_back({"V with (Eq. 7)", t_with, modulatedSpeeds(with_compensation, v_max), kRed, 2, 1.5});

  const double aspect = std::max(trajectoryAspect(with), trajectoryAspect(without));
  const double top_px = (kPageWidthPx / 2.0 - (kWorldMargins.left + kWorldMargins.right) * kCharPx) * aspect +
                        (kWorldMargins.top + kWorldMargins.bottom) * kCharPx;
  const int height = static_cast<int>(top_px) + kSignalsHeightPx;
  const double split = kSignalsHeightPx / static_cast<double>(height);
  return writeFigure(stem, {kPageWidthPx, height}, [&](plstream& pls) {
    const auto top = gridCells(1, 2, {0.0, 1.0, split, 1.0});
    drawTrajectoryPanel(pls, top[0], with);
    drawTrajectoryPanel(pls, top[1], without);
    const auto bottom = gridCells(1, 2, {0.0, 1.0, 0.0, split});
    const Margins m{6.5, 11.0, 4.4, 2.4};
    drawSeriesPanel(pls, bottom[0], m, gamma);
    drawSeriesPanel(pls, bottom[1], m, speed);
  });
}

}  // namespace cp::plots
