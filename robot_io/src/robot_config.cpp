#include "robot_io/robot_config.hpp"

namespace cp::robot_io {

namespace {

double positive(const YamlReader& r, const std::string& key, double fallback) {
  const double v = r.get<double>(key, fallback);
  if (!(v > 0.0)) r.fail(key, "must be > 0 (got " + std::to_string(v) + ")");
  return v;
}

}  // namespace

RobotConfig loadRobotConfig(const YamlReader& robot) {
  RobotConfig c;
  c.driver = robot.get<std::string>("driver", c.driver);
  if (c.driver != "robotino_rest" && c.driver != "sim" && c.driver != "none")
    robot.fail("driver", "must be robotino_rest, sim or none (got '" + c.driver + "')");
  c.rest.url = robot.get<std::string>("url", c.rest.url);
  c.safety.max_speed = positive(robot, "max_speed", c.safety.max_speed);

  const YamlReader rest = robot.childOrEmpty("rest");
  RestParams& p = c.rest;
  p.sid = rest.get<std::string>("sid", p.sid);
  p.resend_hz = positive(rest, "resend_hz", p.resend_hz);
  p.connect_timeout = positive(rest, "connect_timeout", p.connect_timeout);
  p.read_timeout = positive(rest, "read_timeout", p.read_timeout);
  p.odometry_hz = rest.get<double>("odometry_hz", p.odometry_hz);
  if (!(p.odometry_hz >= 0.0)) rest.fail("odometry_hz", "must be >= 0");
  p.stop_zero_duration = positive(rest, "stop_zero_duration", p.stop_zero_duration);
  p.command_ttl = positive(rest, "command_ttl", p.command_ttl);
  p.backoff_initial = positive(rest, "backoff_initial", p.backoff_initial);
  p.backoff_max = positive(rest, "backoff_max", p.backoff_max);

  const YamlReader safety = robot.childOrEmpty("safety");
  SafetyParams& s = c.safety;
  s.max_angular_speed = positive(safety, "max_angular_speed", s.max_angular_speed);
  s.max_linear_accel = positive(safety, "max_linear_accel", s.max_linear_accel);
  s.max_angular_accel = positive(safety, "max_angular_accel", s.max_angular_accel);
  s.command_timeout = positive(safety, "command_timeout", s.command_timeout);
  s.state_timeout = positive(safety, "state_timeout", s.state_timeout);
  s.stop_on_bumper = safety.get<bool>("stop_on_bumper", s.stop_on_bumper);
  s.bumper_latches = safety.get<bool>("bumper_latches", s.bumper_latches);
  return c;
}

}  // namespace cp::robot_io
