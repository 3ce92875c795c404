#pragma once
// Searches on the clearance field's cells: the planner uses them to refuse an
// unreachable goal at once (instead of sampling until the time limit), to
// measure the shortest path a clearance allows, and to choose how much
// clearance to ask OMPL for; tests and benchmarks use them as the reference.
#include <optional>
#include <vector>

#include "planning/clearance_field.hpp"

namespace cp::planning {

/// A grid path: 8-connected A* over cell centres whose clearance is at least
/// the threshold, from the start point to the goal point, then smoothed by
/// line of sight (a point is dropped when the segment that skips it keeps the
/// clearance). `length` is the smoothed polyline's length in metres.
struct GridPath {
  std::vector<cp::Vec2> points;
  double length = 0.0;
};

/// A* on a lattice of blocks of `stride` x `stride` cells of the field. Each
/// block stands for its freest cell (largest clearance), so a coarse lattice
/// still finds the middle of an aisle; a block is passable when that cell's
/// clearance reaches the threshold. With stride 1 this is plain 8-connected A*
/// over cell centres. A coarse lattice trades exactness (it may miss a gap
/// narrower than a block, or cut a corner between blocks) for speed: the
/// planner uses it to choose a clearance, never as the path.
class GridSearch {
 public:
  /// O(cells) to build; keeps a reference to `field`, which must outlive it.
  GridSearch(const ClearanceField& field, int stride = 1);

  /// Shortest lattice path keeping `min_clearance`, smoothed by line of sight
  /// at that clearance; std::nullopt when the goal's block is not reached.
  /// The start and goal blocks are accepted whatever their clearance (the
  /// caller validates the exact points).
  std::optional<GridPath> shortest(const cp::Vec2& start, const cp::Vec2& goal, double min_clearance) const;

  int stride() const { return stride_; }

 private:
  const ClearanceField& field_;
  int stride_;
  int nx_ = 0, ny_ = 0;
  std::vector<float> clearance_;     ///< per block: its best cell's clearance
  std::vector<cp::Vec2> position_;   ///< per block: its best cell's centre
};

/// Shortest grid path keeping `min_clearance` (metres from the path to the
/// nearest obstacle); std::nullopt when the goal cannot be reached that way.
/// The start and goal cells are accepted whatever their clearance (the caller
/// validates the exact points). O(cells log cells) at worst.
std::optional<GridPath> shortestGridPath(const ClearanceField& field, const cp::Vec2& start,
                                         const cp::Vec2& goal, double min_clearance);

/// Greedy line-of-sight smoothing of a polyline at `min_clearance`.
std::vector<cp::Vec2> smoothLineOfSight(const ClearanceField& field, const std::vector<cp::Vec2>& points,
                                        double min_clearance);

double polylineLength(const std::vector<cp::Vec2>& points);

}  // namespace cp::planning
