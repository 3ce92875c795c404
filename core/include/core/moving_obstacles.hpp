#pragma once
// What the robot knows of things that move and carry no tag (people walking
// through, a second robot): discs with a velocity from the camera's
// foreground, and the ranges of the robot's own distance sensors. Both are
// stamped: the collision monitor judges them by their age like every other
// input. World frame unless said otherwise.
#include <vector>

#include "core/geometry.hpp"

namespace cp {

/// One tracked mover: a disc at `position` moving at `velocity`.
struct MovingObstacle {
  int id = -1;                       ///< track id, stable while tracked
  Vec2 position = Vec2::Zero();      ///< m, disc centre
  Vec2 velocity = Vec2::Zero();      ///< m/s
  double radius = 0.25;              ///< m
  double stamp = -1.0;               ///< s, when it was last measured (< 0: never)
};

/// One distance sensor's reading. The Robotino carries nine infrared sensors
/// around its rim, 40 degrees apart; each measures from the robot's surface.
struct RangeReading {
  double bearing = 0.0;       ///< rad, the sensor's direction in the robot frame (0 = ahead, CCW)
  double distance = 0.0;      ///< m from the robot's surface to what it sees; >= max_range: nothing
  double max_range = 0.30;    ///< m, what the sensor can see at most
};

/// Everything about movers at one tick.
struct MoverPicture {
  std::vector<MovingObstacle> movers;
  std::vector<RangeReading> ranges;   ///< empty when the robot has no distance sensors
  double ranges_stamp = -1.0;         ///< s, when `ranges` were read
  bool bumper = false;                ///< the robot's bumper is pressed
};

}  // namespace cp
