#pragma once
// The onboard renderer's walls without a march: the faces between open and
// blocked cells of an occupancy grid (and, with border walls, the map's edge
// next to open cells) as axis-aligned 2-D segments, runs of cell faces on
// one line merged; and, for one eye position, an index of the faces that
// look at it by direction (a pseudo-angle in bins, each bin's faces nearest
// first). A horizontal ray's first face is then found among a few
// candidates of its bin, stopping at the first face farther than the best
// crossing so far. The same face and the same crossing as a cell-by-cell
// march through the grid (up to rounding): a ray that enters blocked cells
// crosses a face that looks at the eye, and the nearest crossing is first.
#include <vector>

#include "core/geometry.hpp"
#include "core/occupancy_grid.hpp"

namespace cp::sim {

/// A face in the map's continuous cell coordinates (cell (i, j) spans
/// [i, i + 1) x [j, j + 1)).
struct WallFace {
  int axis = 0;       ///< 0: on the line x = at, crossed stepping along x; 1: y = at
  int step = 1;       ///< +1 / -1: the step along `axis` that enters the blocked cell through it
  double at = 0.0;    ///< the line
  double lo = 0.0;    ///< extent along the other axis
  double hi = 0.0;
  /// 0..3 as the march numbers the faces: axis * 2 + (step > 0 ? 0 : 1).
  int side() const { return axis * 2 + (step > 0 ? 0 : 1); }
};

class WallFaces {
 public:
  /// The faces of `map`'s blocked cells (occupied or unknown) next to open
  /// ones and, with `border_walls`, the map's edge next to open cells.
  void build(const OccupancyGrid& map, bool border_walls);
  /// Indexes the faces that look at `eye` (cell coordinates) by direction.
  void look(const Vec2& eye);
  /// The first face the ray eye + s dir (cell coordinates, dir != 0) crosses
  /// with 0 < s < s_max: true with s and the face.
  bool first(const Vec2& dir, double s_max, double& s, const WallFace*& face) const;

  std::size_t size() const { return faces_.size(); }

 private:
  static constexpr int kBins = 4096;
  std::vector<WallFace> faces_;
  Vec2 eye_ = Vec2::Zero();
  // Per look(): the faces that look at the eye, each bin's run in bin_faces_
  // (from bin_start_[b] to bin_start_[b + 1]) nearest first, with its
  // squared distance from the eye (a lower bound of any crossing on it).
  struct Entry {
    double dmin2;
    int face;
  };
  std::vector<int> bin_start_;
  std::vector<Entry> bin_faces_;
};

}  // namespace cp::sim
