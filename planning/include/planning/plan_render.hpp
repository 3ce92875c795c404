#pragma once
// A top view of the map with the corridor and the path (plan.png), and
// optionally what happened in a push (trajectory.png, like the paper's
// Fig. 6): robot and object trajectories and target points.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/corridor.hpp"
#include "core/occupancy_grid.hpp"

namespace cp::planning {

struct RenderOptions {
  /// Image pixels per map cell; 0 = chosen so the longer side is about
  /// `target_size_px` (never below 1).
  int pixels_per_cell = 0;
  int target_size_px = 900;
  std::vector<cp::Vec2> robot_trajectory;   ///< drawn blue
  std::vector<cp::Vec2> object_trajectory;  ///< drawn green
  std::vector<cp::Vec2> target_points;      ///< drawn as magenta dots
  std::optional<cp::Vec2> start;            ///< object start: green circle of the object radius
  std::optional<cp::Vec2> goal;             ///< goal: red cross
  bool draw_robot_radius = false;           ///< draw the robot disc at the trajectory's last point
};

/// Maps a world point into a renderPlan() image drawn at `pixels_per_cell`
/// (the map's own frame, so a map with origin yaw is drawn unrotated).
cv::Point2d worldToPixel(const cp::OccupancyGrid& grid, int pixels_per_cell, const cp::Vec2& world);
/// The scale renderPlan() uses for these options.
int renderScale(const cp::OccupancyGrid& grid, const RenderOptions& options);

/// BGR image: free white, obstacles dark, unknown grey; the corridor filled
/// yellow (the union of discs of half its local width along the path) with
/// its edges outlined; the path red.
cv::Mat renderPlan(const cp::OccupancyGrid& grid, const cp::Corridor& corridor, const RenderOptions& options = {});

}  // namespace cp::planning
