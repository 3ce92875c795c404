#include "robot_io/robot_config.hpp"

#include <string>

namespace cp::robot_io {

namespace {

// Every timeout and rate is > 0 (open_lo) unless 0 means "off"; the upper
// bounds are RestBounds' and SafetyBounds' (the Robotino's physical limits
// are hard caps: a typo such as max_speed 1e6 must not remove the cap).
std::vector<ParamDecl<RestParams>> declareRest() {
  using P = RestParams;
  using B = RestBounds;
  return {
      {"sid", &P::sid, 0, 0, "", "Robotino client id sent as ?sid= on every request"},
      {"resend_hz", &P::resend_hz, B::kMinResendHz, B::kMaxRateHz, "Hz", "re-send rate of the current command while moving (the Robotino needs >= 10 Hz to keep moving)"},
      {"connect_timeout", &P::connect_timeout, 0, B::kMaxTimeout, "s", "TCP connect limit per attempt", nullptr, true},
      {"read_timeout", &P::read_timeout, 0, B::kMaxTimeout, "s", "limit on waiting for an answer", nullptr, true},
      {"request_timeout", &P::request_timeout, 0, B::kMaxTimeout, "s", "limit per request: connect and the whole reply", nullptr, true},
      {"link_timeout", &P::link_timeout, 0, B::kMaxTimeout, "s", "no successful command this long while commanding: the link failed (stop, exit 3)", nullptr, true},
      {"odometry_hz", &P::odometry_hz, 0, B::kMaxRateHz, "Hz", "odometry (and bumper) polling rate (0: no polling)"},
      {"poll_bumper", &P::poll_bumper, 0, 1, "", "poll GET /data/bumper with the odometry"},
      {"poll_distance_sensors", &P::poll_distance_sensors, 0, 1, "", "poll GET /data/distancesensorarray with the odometry (the collision monitor needs it on a real robot)"},
      {"distance_sensor_range", &P::distance_sensor_range, 0, B::kMaxDistanceRange, "m", "what the distance sensors see at most (readings are clamped to it)", nullptr, true},
      {"power_hz", &P::power_hz, 0, B::kMaxRateHz, "Hz", "how often GET /data/powermanagement (the battery) is read (0: never)"},
      {"stop_zero_duration", &P::stop_zero_duration, 0, B::kMaxTimeout, "s", "zeros keep being sent this long after a stop", nullptr, true},
      {"command_ttl", &P::command_ttl, 0, B::kMaxTimeout, "s", "a command not renewed this long is replaced by zeros", nullptr, true},
      {"backoff_initial", &P::backoff_initial, 0, B::kMaxTimeout, "s", "first retry delay after a failed request (doubles per failure)", nullptr, true},
      {"backoff_max", &P::backoff_max, 0, B::kMaxTimeout, "s", "longest retry delay", nullptr, true},
      {"failures_degraded", &P::failures_degraded, 1, B::kMaxFailures, "", "consecutive failures on a channel that make the link Degraded"},
      {"failures_failed", &P::failures_failed, 1, B::kMaxFailures, "", "consecutive failures on a channel that make the link Failed"},
  };
}

std::vector<ParamDecl<SafetyParams>> declareSafety() {
  using P = SafetyParams;
  using B = SafetyBounds;
  return {
      {"max_angular_speed", &P::max_angular_speed, 0, B::kMaxAngularSpeed, "rad/s", "limit on the yaw rate (the Robotino's top yaw rate caps it)", nullptr, true},
      {"max_linear_accel", &P::max_linear_accel, 0, B::kMaxLinearAccel, "m/s^2", "limit on the change of the linear velocity, speeding up and slowing down", nullptr, true},
      {"max_angular_accel", &P::max_angular_accel, 0, B::kMaxAngularAccel, "rad/s^2", "limit on the change of the yaw rate", nullptr, true},
      {"command_timeout", &P::command_timeout, 0, B::kMaxTimeout, "s", "an older command is replaced by zeros", nullptr, true},
      {"state_timeout", &P::state_timeout, 0, B::kMaxTimeout, "s", "an older state estimate zeros the command", nullptr, true},
      {"stop_on_bumper", &P::stop_on_bumper, 0, 1, "", "a pressed bumper zeros the command"},
      {"bumper_latches", &P::bumper_latches, 0, 1, "", "a pressed bumper latches a stop (otherwise zeros only while pressed)"},
  };
}

// robot.max_speed sits in `robot:` beside keys other loaders read (radius).
std::vector<ParamDecl<SafetyParams>> declareRobotSpeed() {
  return {{"max_speed", &SafetyParams::max_speed, 0, SafetyBounds::kMaxSpeed, "m/s",
           "limit on the linear speed (the Robotino's top speed caps it)", nullptr, true}};
}

std::vector<ParamDecl<RobotConfig>> declareDriver() {
  static const std::vector<std::string> drivers = {"robotino_rest", "sim", "none"};
  return {{"driver", &RobotConfig::driver, 0, 0, "", "the robot's driver", &drivers}};
}

/// Each declaration list built once, on first use (one static per function).
template <auto declare>
const auto& once() {
  static const auto decls = declare();
  return decls;
}

}  // namespace

const std::vector<ParamDecl<RestParams>>& restParamDecls() { return once<declareRest>(); }
const std::vector<ParamDecl<SafetyParams>>& safetyParamDecls() { return once<declareSafety>(); }

std::string robotParamsMarkdownTable(const std::string& section) {
  if (section == "robot")
    return declaredMarkdownHeader() + declaredMarkdownRows(once<declareDriver>()) +
           declaredMarkdownRows(once<declareRobotSpeed>());
  if (section == "rest") return declaredMarkdownTable(restParamDecls());
  if (section == "safety") return declaredMarkdownTable(safetyParamDecls());
  throw InputError("robot: no section '" + section + "'");
}

RobotConfig loadRobotConfig(const YamlReader& robot) {
  RobotConfig c = readDeclaredKeys(robot, once<declareDriver>(), RobotConfig{});
  c.rest.url = robot.get<std::string>("url", c.rest.url);
  const YamlReader rest = robot.childOrEmpty("rest");
  c.rest = readDeclared(rest, restParamDecls(), c.rest);
  if (c.rest.backoff_initial > c.rest.backoff_max)
    rest.fail("backoff_initial", "must not exceed backoff_max (" + std::to_string(c.rest.backoff_max) + " s; got " +
                                     std::to_string(c.rest.backoff_initial) + " s)");
  if (c.rest.failures_failed < c.rest.failures_degraded)
    rest.fail("failures_failed", "must be >= failures_degraded (" + std::to_string(c.rest.failures_degraded) +
                                     "; got " + std::to_string(c.rest.failures_failed) + ")");
  c.safety = readDeclaredKeys(robot, once<declareRobotSpeed>(), c.safety);
  c.safety = readDeclared(robot.childOrEmpty("safety"), safetyParamDecls(), c.safety);
  return c;
}

}  // namespace cp::robot_io
