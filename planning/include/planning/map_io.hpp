#pragma once
// Occupancy maps in the ROS map_server format: a YAML file with
//   image            PGM/PNG path, relative to the YAML file
//   resolution       metres per pixel (> 0)
//   origin           [x, y, yaw]: world pose of the lower-left pixel's corner
//   occupied_thresh  occupancy probability above which a pixel is occupied
//   free_thresh      occupancy probability below which a pixel is free
//   negate           0/1 (or true/false): whether white means occupied
//   mode             optional: trinary (default) | scale | raw — scale is read
//                    as trinary (the grid is binary with unknown); raw is
//                    refused.
// A pixel's occupancy probability is p = (255 - v) / 255 (v / 255 with
// negate); p > occupied_thresh is occupied, p < free_thresh free, the rest
// unknown (planned around like an obstacle). An alpha channel, where present,
// is ignored.
#include <filesystem>

#include "core/occupancy_grid.hpp"

namespace cp::planning {

/// Loads and validates a map. Throws cp::InputError naming the file and the
/// key (image, resolution, origin, occupied_thresh, free_thresh, negate, mode)
/// on any missing, malformed or inconsistent value, or an unreadable image.
cp::OccupancyGrid loadMap(const std::filesystem::path& map_yaml);

/// Writes a grid as map_server YAML + PGM (occupied 0, free 254, unknown 205);
/// `map_yaml` names the YAML, the PGM goes beside it with the same stem.
/// Throws cp::InputError when a file cannot be written.
void saveMap(const cp::OccupancyGrid& grid, const std::filesystem::path& map_yaml);

}  // namespace cp::planning
