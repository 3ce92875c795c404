#pragma once
// A static occupancy map in world coordinates, as the ROS map_server defines
// it. planning loads it from YAML + image; sim builds obstacles from it.
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace cp {

struct OccupancyGrid {
  int width = 0;             ///< cells along x
  int height = 0;            ///< cells along y
  double resolution = 0.05;  ///< metres per cell
  Pose2 origin;              ///< world pose of the lower-left corner of cell (0, 0)
  /// Row-major, row 0 at the *bottom* (world y grows with the row index), one
  /// byte per cell: 1 occupied, 0 free, 255 unknown (treated as occupied).
  std::vector<std::uint8_t> cells;

  bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  std::uint8_t at(int cx, int cy) const { return cells[static_cast<std::size_t>(cy) * width + cx]; }
  bool blocked(int cx, int cy) const { return !inBounds(cx, cy) || at(cx, cy) != 0; }

  /// World point -> cell (floor of the continuous cell coordinate).
  void worldToCell(const Vec2& p, int& cx, int& cy) const {
    const Vec2 local = origin.transformToLocal(p) / resolution;
    cx = static_cast<int>(std::floor(local.x()));
    cy = static_cast<int>(std::floor(local.y()));
  }
  /// Centre of a cell in the world.
  Vec2 cellCentre(int cx, int cy) const {
    return origin.transformToWorld(Vec2((cx + 0.5) * resolution, (cy + 0.5) * resolution));
  }
  double widthMetres() const { return width * resolution; }
  double heightMetres() const { return height * resolution; }
};

}  // namespace cp
