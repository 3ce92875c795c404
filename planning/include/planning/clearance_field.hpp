#pragma once
// Distance from any world point to the nearest obstacle, from an OpenCV
// Euclidean distance transform of the occupancy grid. Values are signed:
// positive in free space, negative inside obstacles (so a gradient step
// always points out of them). Unknown cells and everything outside the map
// count as obstacles.
//
// Accuracy: the transform measures cell centre to obstacle cell centre; the
// field subtracts half a cell so it measures to the obstacle's *edge* (exact
// against straight walls, within 0.21 cell near corners), and queries
// interpolate bilinearly between cell centres, so a point between cells gets
// a sub-cell value rather than its cell's.
#include <vector>

#include "core/geometry.hpp"
#include "core/occupancy_grid.hpp"

namespace cp::planning {

class ClearanceField {
 public:
  ClearanceField() = default;
  /// Builds the field (O(cells)); the grid is copied, not referenced.
  explicit ClearanceField(const cp::OccupancyGrid& grid);

  /// Metres from `world` to the nearest obstacle edge, bilinear between cell
  /// centres; negative inside obstacles and outside the map.
  double clearance(const cp::Vec2& world) const;
  /// World-frame gradient of clearance() (unit length where the field is a
  /// true distance; zero on ridges and plateaus): the direction of escape.
  cp::Vec2 gradient(const cp::Vec2& world) const;

  /// True when every point of the segment a-b has clearance >= min_clearance.
  /// Marches along the segment by the clearance surplus (the field is a
  /// distance, so nothing closer can hide in that step), never by less than
  /// a quarter cell: exact to a quarter cell, and fast in open space.
  bool segmentClear(const cp::Vec2& a, const cp::Vec2& b, double min_clearance) const;
  /// The smallest clearance along a-b, sampled every quarter cell.
  double minClearanceOnSegment(const cp::Vec2& a, const cp::Vec2& b) const;

  /// Clearance at the centre of cell (cx, cy); out of range -> negative.
  double cellClearance(int cx, int cy) const {
    if (cx < -1 || cy < -1 || cx > grid_.width || cy > grid_.height) return -grid_.resolution;
    return field_[static_cast<std::size_t>(cy + 1) * stride_ + (cx + 1)];
  }
  /// The largest clearance anywhere in the map.
  double maxClearance() const { return max_clearance_; }
  const cp::OccupancyGrid& grid() const { return grid_; }
  bool empty() const { return field_.empty(); }

 private:
  /// Continuous coordinates in the padded field (cell centres at integers).
  void toField(const cp::Vec2& world, double& fx, double& fy) const;
  double sample(int ix, int iy) const;

  cp::OccupancyGrid grid_;
  std::vector<float> field_;  ///< (width + 2) x (height + 2), row 0 at the bottom, 1-cell border
  int stride_ = 0;
  int rows_ = 0;
  double max_clearance_ = 0.0;
};

}  // namespace cp::planning
