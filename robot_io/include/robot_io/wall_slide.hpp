#pragma once
// Sliding along a static obstacle instead of driving into it. The pushing
// skill knows the corridor, not the walls beside it: pushing a box along a
// wall or the divider's face, its small turns towards the face (aligning
// with the object) met the face 1-2 cm off, and the collision monitor's
// distance sensors then held the robot until the push's timeout (box
// delivery, divider seed 7: 300 s held 1 cm below the divider, the push
// itself parallel to it). Within `band` of the map's nearest static
// obstacle the part of the command that heads into it is removed; the
// rest (along the face, or away from it) is kept. A holonomic base can
// always do that. Depends on core only.
#include "core/geometry.hpp"

namespace cp::robot_io {

/// `cmd` (robot frame) without its component towards the nearest obstacle
/// while the robot's disc is within `band` of it. `away` is the world-frame
/// unit direction away from that obstacle (the clearance field's gradient),
/// `gap` the disc's distance to it (clearance minus radius); `robot` the
/// robot's pose. The heading rate is kept. Unchanged when gap >= band or
/// the command heads away already.
Twist2 slideAlongObstacle(const Twist2& cmd, const Pose2& robot, const Vec2& away, double gap, double band);

}  // namespace cp::robot_io
