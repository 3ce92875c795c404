#include "robot_io/robot_config.hpp"

#include <cstdio>

namespace cp::robot_io {

namespace {

/// A number in (lo, hi] (or [lo, hi] with lo_inclusive); the error names the
/// file and the full key. NaN and infinities fail the range test.
double bounded(const YamlReader& r, const std::string& key, double fallback, double lo, double hi,
               const char* unit, bool lo_inclusive = false, const char* why = "") {
  const double v = r.get<double>(key, fallback);
  const bool ok = (lo_inclusive ? v >= lo : v > lo) && v <= hi;
  if (!ok) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "must be %s %g and at most %g %s%s (got %g)",
                  lo_inclusive ? ">=" : ">", lo, hi, unit, why, v);
    r.fail(key, msg);
  }
  return v;
}

int boundedInt(const YamlReader& r, const std::string& key, int fallback, int lo, int hi) {
  const int v = r.get<int>(key, fallback);
  if (v < lo || v > hi)
    r.fail(key, "must be within " + std::to_string(lo) + ".." + std::to_string(hi) + " (got " +
                    std::to_string(v) + ")");
  return v;
}

void readRest(const YamlReader& rest, RestParams& p) {
  using B = RestBounds;
  p.sid = rest.get<std::string>("sid", p.sid);
  p.resend_hz = bounded(rest, "resend_hz", p.resend_hz, B::kMinResendHz, B::kMaxRateHz, "Hz", true,
                        " (the Robotino needs >= 10 Hz to keep moving)");
  p.connect_timeout = bounded(rest, "connect_timeout", p.connect_timeout, 0, B::kMaxTimeout, "s");
  p.read_timeout = bounded(rest, "read_timeout", p.read_timeout, 0, B::kMaxTimeout, "s");
  p.request_timeout = bounded(rest, "request_timeout", p.request_timeout, 0, B::kMaxTimeout, "s");
  p.link_timeout = bounded(rest, "link_timeout", p.link_timeout, 0, B::kMaxTimeout, "s");
  p.odometry_hz = bounded(rest, "odometry_hz", p.odometry_hz, 0, B::kMaxRateHz, "Hz", true,
                          " (0 = no polling)");
  p.poll_bumper = rest.get<bool>("poll_bumper", p.poll_bumper);
  p.poll_distance_sensors = rest.get<bool>("poll_distance_sensors", p.poll_distance_sensors);
  p.distance_sensor_range =
      bounded(rest, "distance_sensor_range", p.distance_sensor_range, 0, B::kMaxDistanceRange, "m");
  p.power_hz = bounded(rest, "power_hz", p.power_hz, 0, B::kMaxRateHz, "Hz", true, " (0 = never)");
  p.stop_zero_duration =
      bounded(rest, "stop_zero_duration", p.stop_zero_duration, 0, B::kMaxTimeout, "s");
  p.command_ttl = bounded(rest, "command_ttl", p.command_ttl, 0, B::kMaxTimeout, "s");
  p.backoff_initial = bounded(rest, "backoff_initial", p.backoff_initial, 0, B::kMaxTimeout, "s");
  p.backoff_max = bounded(rest, "backoff_max", p.backoff_max, 0, B::kMaxTimeout, "s");
  if (p.backoff_initial > p.backoff_max)
    rest.fail("backoff_initial", "must not exceed backoff_max (" + std::to_string(p.backoff_max) +
                                     " s; got " + std::to_string(p.backoff_initial) + " s)");
  p.failures_degraded = boundedInt(rest, "failures_degraded", p.failures_degraded, 1, B::kMaxFailures);
  p.failures_failed = boundedInt(rest, "failures_failed", p.failures_failed, 1, B::kMaxFailures);
  if (p.failures_failed < p.failures_degraded)
    rest.fail("failures_failed", "must be >= failures_degraded (" +
                                     std::to_string(p.failures_degraded) + "; got " +
                                     std::to_string(p.failures_failed) + ")");
}

void readSafety(const YamlReader& robot, const YamlReader& safety, SafetyParams& s) {
  using B = SafetyBounds;
  s.max_speed = bounded(robot, "max_speed", s.max_speed, 0, B::kMaxSpeed, "m/s",
                        false, ", the Robotino's top speed");
  s.max_angular_speed = bounded(safety, "max_angular_speed", s.max_angular_speed, 0,
                                B::kMaxAngularSpeed, "rad/s", false, ", the Robotino's top yaw rate");
  s.max_linear_accel =
      bounded(safety, "max_linear_accel", s.max_linear_accel, 0, B::kMaxLinearAccel, "m/s^2");
  s.max_angular_accel =
      bounded(safety, "max_angular_accel", s.max_angular_accel, 0, B::kMaxAngularAccel, "rad/s^2");
  s.command_timeout =
      bounded(safety, "command_timeout", s.command_timeout, 0, B::kMaxTimeout, "s");
  s.state_timeout = bounded(safety, "state_timeout", s.state_timeout, 0, B::kMaxTimeout, "s");
  s.stop_on_bumper = safety.get<bool>("stop_on_bumper", s.stop_on_bumper);
  s.bumper_latches = safety.get<bool>("bumper_latches", s.bumper_latches);
}

}  // namespace

RobotConfig loadRobotConfig(const YamlReader& robot) {
  RobotConfig c;
  c.driver = robot.get<std::string>("driver", c.driver);
  if (c.driver != "robotino_rest" && c.driver != "sim" && c.driver != "none")
    robot.fail("driver", "must be robotino_rest, sim or none (got '" + c.driver + "')");
  c.rest.url = robot.get<std::string>("url", c.rest.url);
  readRest(robot.childOrEmpty("rest"), c.rest);
  readSafety(robot, robot.childOrEmpty("safety"), c.safety);
  return c;
}

}  // namespace cp::robot_io
