#pragma once
// A robot that a push left wedged (its bumper pressed against a wall, a
// column or the divider, or its disc closer to one than the planner
// admits) cannot start its next travel: the safety layer zeros every
// command while the bumper is pressed, and the planner refuses a start that
// close. Backing out drives it slowly straight away from the nearest
// obstacle (the clearance field's gradient, re-read every tick) until its
// disc is clear of every obstacle by a margin. Only this manoeuvre runs with
// the bumper's stop off (it is what the robot backs out of); every other
// limit of the safety layer, the operator's stop and the stale-state check
// stay in force, and the robot is halted at the end.
#include <functional>
#include <string>

#include "core/occupancy_grid.hpp"
#include "pipeline/tick_state.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

struct BackoutParams {
  double speed = 0.08;        ///< m/s, away from the obstacle
  double clear = 0.06;        ///< m between the robot's disc and the nearest obstacle: free
  double most = 0.6;          ///< m at most it drives, then gives up
  double time_limit = 20.0;   ///< s, then it gives up
  /// Polled every tick: true halts the robot and ends the manoeuvre.
  std::function<bool()> stop_requested;
};

struct BackoutResult {
  bool needed = false;        ///< the robot was wedged when it began
  bool freed = false;         ///< it ended clear (or was never wedged)
  bool stopped = false;       ///< the operator's stop
  bool input_ended = false;   ///< the source ended (a fault for the caller)
  double moved_m = 0.0;       ///< m driven
  std::string reason;         ///< why it did not free the robot
};

/// True when the robot at `at` is wedged on `map`: its disc of `radius`
/// lies closer than `clear` to an obstacle, or `bumper` is pressed.
bool robotWedged(const OccupancyGrid& map, const Vec2& at, double radius, double clear, bool bumper);

/// Backs the robot out of a wedge on `map` (the walls and columns, and any
/// object it must keep off) through its own safety layer on `driver`
/// (`safety` with stop_on_bumper off); returns at once when it is not
/// wedged. `st` holds the last tick's state afterwards.
BackoutResult backOut(StateSource& source, robot_io::Driver& driver, const robot_io::SafetyParams& safety,
                      const OccupancyGrid& map, double radius, const BackoutParams& params, TickState& st);

}  // namespace cp::pipeline
