#pragma once
// Which object to deliver next: the one whose robot travel (robot to
// object) plus push (object to its goal) is shortest from where the robot
// stands now; asked again after every delivery, since the room changes
// (objects nudged, the robot elsewhere, goals taken).
#include <vector>

#include "core/geometry.hpp"

namespace cp::pipeline {

struct TidyCandidate {
  int index = 0;     ///< the caller's object index
  Vec2 position;     ///< where the object lies now
  Vec2 goal;         ///< where it would go
};

/// The index of the cheapest candidate by straight-line travel + push
/// length (ties: the lower index); -1 when there is none.
int nextToDeliver(const Vec2& robot, const std::vector<TidyCandidate>& candidates);

}  // namespace cp::pipeline
