#pragma once
// The scene file's `robot:` section (docs/formats.md) as driver and safety
// parameters. Every key is optional; errors name the file and the full key.
#include <string>

#include "core/config.hpp"
#include "robot_io/robotino_rest.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::robot_io {

struct RobotConfig {
  std::string driver = "robotino_rest";  ///< robotino_rest | sim | none
  RestParams rest;                       ///< rest.url from robot.url
  SafetyParams safety;                   ///< safety.max_speed from robot.max_speed
};

/// Reads `robot.driver`, `robot.url`, `robot.max_speed`, and optional
/// `robot.rest: {sid, resend_hz, connect_timeout, read_timeout,
/// request_timeout, link_timeout, odometry_hz, poll_bumper,
/// stop_zero_duration, command_ttl, backoff_initial, backoff_max,
/// failures_degraded, failures_failed}` and `robot.safety:
/// {max_angular_speed, max_linear_accel, max_angular_accel, command_timeout,
/// state_timeout, stop_on_bumper, bumper_latches}`. Every number is checked
/// against its bounds (RestBounds, SafetyBounds: the Robotino's physical
/// limits are hard caps); a value outside throws cp::InputError naming the
/// file and the full key. `robot` is the reader of the `robot` mapping (may be empty).
RobotConfig loadRobotConfig(const YamlReader& robot);

}  // namespace cp::robot_io
