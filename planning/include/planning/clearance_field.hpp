#pragma once
// Distance from any world point to the nearest obstacle, from an OpenCV
// Euclidean distance transform of the occupancy grid. Values are signed:
// positive in free space, negative inside obstacles (so a gradient step
// always points out of them). Unknown cells and everything outside the map
// count as obstacles.
//
// Accuracy: a labelled distance transform gives every cell its nearest
// obstacle cell (and every obstacle cell its nearest free cell); a query takes
// the candidates of the four cells around the point and returns the exact
// distance from the point to the nearest candidate cell's *square*. So a
// point on the ridge between two walls gets the true half-gap (bilinear
// interpolation of cell values would lose half a cell exactly there, where
// the corridor width is decided), and the gradient is the exact unit vector
// away from the nearest obstacle. The transform itself uses OpenCV's 5x5
// approximate metric to pick candidates, so the chosen obstacle can be a
// near-tie rather than the true nearest: an error far below a cell.
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/occupancy_grid.hpp"

namespace cp::planning {

class ClearanceField {
 public:
  ClearanceField() = default;
  /// Builds the field (O(cells)); the grid is copied, not referenced.
  explicit ClearanceField(const cp::OccupancyGrid& grid);

  /// Metres from `world` to the nearest obstacle cell's edge; negative (minus
  /// the distance to free space) inside obstacles and outside the map.
  double clearance(const cp::Vec2& world) const;
  /// World-frame unit gradient of clearance(): the direction away from the
  /// nearest obstacle (towards free space inside an obstacle).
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
  /// Signed distance and the local-frame unit direction of increase, in
  /// metres, for a point in map-local metres.
  double evaluate(const cp::Vec2& local, cp::Vec2* direction) const;

  cp::OccupancyGrid grid_;
  /// Padded index (cell (cx, cy) at (cx + 1, cy + 1), 1-cell obstacle border)
  /// -> padded index of its nearest cell of the other kind.
  std::vector<std::int32_t> nearest_;
  std::vector<std::uint8_t> free_;  ///< padded: 1 free, 0 obstacle
  std::vector<float> field_;        ///< clearance at each padded cell centre
  int stride_ = 0;
  int rows_ = 0;
  double max_clearance_ = 0.0;
};

}  // namespace cp::planning
