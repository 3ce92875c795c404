#pragma once
// The Robotino REST payloads (docs/formats.md, "Robotino REST API"), as pure functions so that the
// exact wire format is tested without a network.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "core/moving_obstacles.hpp"
#include "robot_io/driver.hpp"

namespace cp::robot_io {

/// Body of POST /data/omnidrive: "[vx,vy,omega]" (m/s, m/s, rad/s, robot frame).
/// Non-finite components are sent as 0 (a NaN must never reach the robot).
std::string formatOmnidrive(const cp::Twist2& robot_frame);

/// Parses "[x, y, phi, vx, vy, omega, seq]". Returns nullopt and sets `error`
/// on malformed JSON, a wrong length or a non-finite number. `stamp` is left -1.
std::optional<Odometry> parseOdometry(std::string_view body, std::string& error);

/// Parses {"value": bool}.
std::optional<bool> parseBumper(std::string_view body, std::string& error);

/// Parses the distance sensor array: a JSON array of finite numbers (metres).
std::optional<std::vector<double>> parseDistances(std::string_view body, std::string& error);

/// The Robotino's distance sensor array as readings: sensor i (of n, the
/// Robotino has 9) at bearing i x 360/n deg from the front, counter-clockwise,
/// its value the distance from the robot's surface (m), clamped to
/// [0, max_range] (the infrared sensors see about 0.04-0.30 m).
std::vector<cp::RangeReading> rangeReadingsOf(const std::vector<double>& metres, double max_range);

/// Parses {"voltage": V, "current": A, "batteryLow": bool} (missing keys: 0 / false).
std::optional<PowerState> parsePower(std::string_view body, std::string& error);

}  // namespace cp::robot_io
