#include "plots/trajectory_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure_stream.hpp"
#include "panel.hpp"
#include "trajectory_panel.hpp"

namespace cp::plots {

namespace {
using namespace detail;
// Pixels of one panel's plot area along x; its height follows the world's aspect.
constexpr double kPlotWidthPx = 620.0;
}  // namespace

FigureFiles writeTrajectoryPanels(const std::filesystem::path& stem, const std::vector<TrajectoryPanel>& panels,
                                  int columns, const std::string& title) {
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  const int cols = columns > 0 ? std::min(columns, n) : n;
  const int rows = (n + cols - 1) / cols;
  double aspect = 0.25, right = kWorldMargins.right;
  for (const auto& p : panels) {
    aspect = std::max(aspect, trajectoryAspect(p));
    right = std::max(right, trajectoryMargins(p).right);
  }
  const double cell_w = kPlotWidthPx + (kWorldMargins.left + right) * kCharPx;
  const double cell_h = kPlotWidthPx * aspect + (kWorldMargins.bottom + kWorldMargins.top) * kCharPx;
  const double title_h = title.empty() ? 0.0 : kPageTitleChars * kCharPx;
  const PageSize page{pageWidthFor(static_cast<int>(cols * cell_w), title), static_cast<int>(rows * cell_h + title_h)};
  return writeFigure(stem, page, [&](plstream& pls) {
    drawPageTitle(pls, title);
    const auto cells = gridCells(rows, cols, title.empty() ? Cell{} : belowPageTitle(page.height_px));
    for (std::size_t i = 0; i < panels.size(); ++i) drawTrajectoryPanel(pls, cells[i], panels[i]);
    if (panels.empty()) {
      placePanel(pls, cells[0], kWorldMargins, {0, 1}, {0, 1});
      drawFrame(pls, {"", "x [m]", "y [m]"});
      noteInPanel(pls, "no samples");
    }
  });
}

FigureFiles writeTrajectoryFigure(const std::filesystem::path& stem, const OccupancyGrid& map, const Corridor& corridor,
                                  std::span<const TelemetryRow> trace, std::optional<Vec2> goal,
                                  const std::string& title) {
  return writeTrajectoryPanels(stem, {TrajectoryPanel{title, &map, corridor, trace, goal, std::nullopt}});
}

FigureFiles writePlanFigure(const std::filesystem::path& stem, const OccupancyGrid& map, const Corridor& corridor,
                            const Vec2& start, const Vec2& goal) {
  char title[96];
  std::snprintf(title, sizeof title, "plan: %.2f m path, corridor w = %.2f m", corridor.path().length(),
                corridor.width());
  return writeTrajectoryPanels(stem, {TrajectoryPanel{title, &map, corridor, {}, goal, start}});
}

}  // namespace cp::plots
