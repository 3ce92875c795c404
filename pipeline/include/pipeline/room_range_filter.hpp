#pragma once
// The push of one object of a room to tidy: the robot's distance-sensor
// readings that end on another object of the room are dropped (read as
// nothing in range) before the collision monitor sees them. Those objects
// are known and pushable: the robot may shove one on its way (the room is
// looked at again after every push, and the next plans start where they
// lie), whereas the monitor would stop the robot for good in front of one,
// as before a wall, since no replan around a mover applies. People, walls
// and anything else the sensors see still stop it.
#include <functional>
#include <vector>

#include "core/moving_obstacles.hpp"
#include "pipeline/tick_state.hpp"

namespace cp::pipeline {

class RoomRangeFilter : public StateSource {
 public:
  /// `others` gives, each tick, the discs (centre, radius) of the room's
  /// other objects; a reading ending within `tolerance` of one is dropped.
  /// The sensors sit on the rim of a robot of `robot_radius`.
  RoomRangeFilter(StateSource& inner, std::function<std::vector<MovingObstacle>()> others, double robot_radius,
                  double tolerance);

  bool next(TickState& out) override;
  std::string endReason() const override { return inner_.endReason(); }
  bool endIsNormal() const override { return inner_.endIsNormal(); }
  std::optional<std::string> inputFault() const override { return inner_.inputFault(); }
  std::optional<PerceptionCounts> perceptionCounts() const override { return inner_.perceptionCounts(); }
  bool settle(double seconds, TickState& out) override { return inner_.settle(seconds, out); }

  long dropped() const { return dropped_; }  ///< readings dropped so far

 private:
  StateSource& inner_;
  std::function<std::vector<MovingObstacle>()> others_;
  double robot_radius_;
  double tolerance_;
  long dropped_ = 0;
};

}  // namespace cp::pipeline
