#pragma once
// room.png of a tidy run: the map, the receptacle, the robot's track, and
// every object's track from where it stood to where it ended, numbered by
// the order it was delivered in (an undelivered one ends in a cross). One
// look tells the order the robot chose and which object went astray.
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/occupancy_grid.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

struct RoomFigureObject {
  std::string name;
  double radius = 0.1;
  Vec2 start = Vec2::Zero();
  Vec2 end = Vec2::Zero();
  std::vector<Vec2> track;  ///< where it was pushed (every push of it, in order)
  int order = -1;           ///< 0-based delivery order; -1 not delivered
};

struct RoomFigure {
  std::string title;
  const OccupancyGrid* map = nullptr;  ///< required
  std::vector<Vec2> receptacle;        ///< its outline; empty when the room has none
  std::vector<RoomFigureObject> objects;
  std::vector<Vec2> robot_track;
};

/// <stem>.png and <stem>.svg. InputError naming the file when it cannot be
/// written.
FigureFiles writeRoomFigure(const std::filesystem::path& stem, const RoomFigure& figure);

}  // namespace cp::plots
