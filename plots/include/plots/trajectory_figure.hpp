#pragma once
// Top views of a push (the paper's Fig. 1, 6 and 8): the map's obstacles,
// the corridor (yellow) and its path (red), the robot (blue) and object
// (orange) trajectories with their discs at start and end, target points
// (green) and the goal. Axes in metres, 1 m = 1 m on both.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/corridor.hpp"
#include "core/occupancy_grid.hpp"
#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

struct TrajectoryPanel {
  std::string title;
  /// Drawn under the corridor when given, and the view is the whole map;
  /// without a map the view is the corridor and the trajectories.
  const OccupancyGrid* map = nullptr;
  Corridor corridor;
  std::span<const TelemetryRow> trace;  ///< robot, object and target per tick; NaN samples are gaps
  std::optional<Vec2> goal;             ///< drawn as a cross
  std::optional<Vec2> start;            ///< object start disc, for a plan without a trace
};

/// Panels side by side (`columns` per row; 0 = all in one row), under the
/// figure's `title` when given (e.g. which sample of the trials is drawn).
FigureFiles writeTrajectoryPanels(const std::filesystem::path& stem, const std::vector<TrajectoryPanel>& panels,
                                  int columns = 0, const std::string& title = "");

/// trajectory.png of a push: one panel on the map.
FigureFiles writeTrajectoryFigure(const std::filesystem::path& stem, const OccupancyGrid& map, const Corridor& corridor,
                                  std::span<const TelemetryRow> trace, std::optional<Vec2> goal,
                                  const std::string& title = "push");

/// plan.png: map, corridor, path, object start and goal.
FigureFiles writePlanFigure(const std::filesystem::path& stem, const OccupancyGrid& map, const Corridor& corridor,
                            const Vec2& start, const Vec2& goal);

}  // namespace cp::plots
