#pragma once
// The live room's rule for an object a look at the room did not see: the
// robot's body may hide a tag beside it (its height seen obliquely by the
// overhead camera hides a tag a few cm away, as after a push that left the
// robot next to the object it delivered), and only the robot could have
// moved an object it stands beside, so such an object is kept where it was
// last seen. Any other unseen object is lost: the run cannot go on without
// knowing where it is (a runtime fault naming it).
#include <string>

#include "core/geometry.hpp"

namespace cp::pipeline {

/// m past touching the robot's disc within which an unseen object counts
/// as hidden by the robot's body.
constexpr double kHiddenBesideRobot = 0.1;

struct UnseenObject {
  std::string name;    ///< for the message
  int tag = 0;
  double radius = 0.0; ///< m, its bounding circle
  Vec2 last_seen = Vec2::Zero();
};

struct UnseenVerdict {
  bool kept = false;    ///< beside the robot: where it was last seen
  double apart = 0.0;   ///< m between its last sighting and the robot's centre
  /// The warning (kept) or the runtime fault's text (lost), naming the
  /// object; `camera` and `looked_s` (how long the look searched) and `t`
  /// (s, the run's clock) go into the fault's text.
  std::string message;
};

/// The verdict on `object`, unseen while the robot (disc of `robot_radius`)
/// stands at `robot`.
UnseenVerdict judgeUnseen(const UnseenObject& object, const Vec2& robot, double robot_radius,
                          const std::string& camera, double looked_s, double t);

}  // namespace cp::pipeline
