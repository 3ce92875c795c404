#pragma once
// Between two pushes of a room the robot crosses it: from where the last
// push left it to a staging point behind the next object, along a path
// planned for the robot's disc around the walls and every object (the
// pushing skill's own approach drives straight at the object and would
// stop for good in front of a column). Each tick goes through the safety
// layer, which limits and sends the command; the robot is halted (not
// latched) at the end, and the push takes over from there.
#include <functional>
#include <optional>
#include <string>

#include "core/geometry.hpp"
#include "core/path.hpp"
#include "pipeline/tick_state.hpp"
#include "planning/clearance_field.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

struct TravelParams {
  double speed = 0.15;       ///< m/s along the path (the skill's V_max)
  double lookahead = 0.3;    ///< m ahead on the path the robot steers at
  double arrive = 0.08;      ///< m from the path's end: arrived
  double yaw_gain = 1.5;     ///< 1/s, turning to face `face`
  double max_yaw_rate = 1.0; ///< rad/s
  double time_limit = 120.0; ///< s, then the travel gives up (the push's approach goes on from there)
  /// The map's clearance (null: none). With it, the point steered at is
  /// pulled back along the path until the straight line to it keeps the
  /// robot's disc `room_margin` off every obstacle: steering 0.3 m ahead
  /// cut the U round the divider's end, planned 5 cm off it, into its
  /// corner ("stopped: bumper").
  const planning::ClearanceField* room = nullptr;
  double radius = 0.23;      ///< m, the robot's disc (with `room`)
  double room_margin = 0.02; ///< m
  /// Polled every tick: true (Ctrl-C, the operator) halts the robot and ends the travel.
  std::function<bool()> stop_requested;
};

struct TravelResult {
  bool arrived = false;
  bool input_ended = false;  ///< the source ended (a fault for the caller)
  bool stopped = false;      ///< the operator's stop
  double time_s = 0.0;
  std::string reason;
};

/// Drives the robot along `path` (its centre's waypoints) to the end,
/// turning to face `face`; `st` holds the last tick's state afterwards.
TravelResult travelAlong(StateSource& source, robot_io::SafetyLayer& safety, const Path& path, const Vec2& face,
                         const TravelParams& params, TickState& st);

}  // namespace cp::pipeline
