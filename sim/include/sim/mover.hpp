#pragma once
// A thing that moves through the simulated room on its own: a person (a disc
// of 0.2-0.3 m radius seen from above as head and shoulders, no tag) or a
// second robot. It walks a route of waypoints at each leg's speed, may stand
// at a waypoint for a while, and, like a real person, stops rather than walk
// into a robot that stands still. It is a kinematic body: it blocks the robot
// and the object and is not pushed by them.
#include <vector>

#include "core/geometry.hpp"

namespace cp::sim {

struct MoverWaypoint {
  Vec2 position = Vec2::Zero();  ///< m, world frame
  double speed = 1.0;            ///< m/s on the leg that ends here (0.3-1.4 for a person)
  double pause_s = 0.0;          ///< s standing here before the next leg
};

enum class MoverKind { Person, Robot };

struct MoverSpec {
  MoverKind kind = MoverKind::Person;
  double radius = 0.25;                ///< m
  Vec2 start = Vec2::Zero();           ///< m, where it stands at t = 0
  double start_delay_s = 0.0;          ///< s standing at `start` before walking
  std::vector<MoverWaypoint> route;    ///< empty: it stands at `start`
  bool loop = false;                   ///< after the last waypoint, walk the route again
};

/// Where a mover is and how it moves now (ground truth).
struct MoverState {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double radius = 0.25;
  MoverKind kind = MoverKind::Person;
  double heading = 0.0;  ///< rad, the way it faces: along its current (or last) leg
};

}  // namespace cp::sim
