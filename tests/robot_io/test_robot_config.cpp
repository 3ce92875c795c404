// The scene's robot: section: every number within its bounds, the Robotino's
// physical limits as hard caps, and each refusal naming the file and the key.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.hpp"
#include "formats_table.hpp"
#include "robot_io/robot_config.hpp"
#include "robot_io/safety_layer.hpp"

using namespace cp::robot_io;

namespace {

std::string writeScene(const std::string& robot_yaml) {
  static int n = 0;
  const std::string file = ::testing::TempDir() + "robot_config_" + std::to_string(++n) + ".yaml";
  std::ofstream(file) << "robot:\n" << robot_yaml;
  return file;
}

RobotConfig load(const std::string& file) {
  return loadRobotConfig(cp::YamlReader::fromFile(file).childOrEmpty("robot"));
}

/// The message of the InputError loading `robot_yaml` throws ("" when none).
std::string refusal(const std::string& robot_yaml, std::string* file_out = nullptr) {
  const std::string file = writeScene(robot_yaml);
  if (file_out) *file_out = file;
  try {
    load(file);
  } catch (const cp::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RobotConfig, DefaultsAndSaneValuesLoad) {
  const RobotConfig c = load(writeScene(
      "  url: http://127.0.0.1:8080\n  max_speed: 0.5\n"
      "  rest: {link_timeout: 0.8, request_timeout: 0.3, resend_hz: 25}\n"
      "  safety: {max_angular_speed: 2.0}\n"));
  EXPECT_DOUBLE_EQ(c.safety.max_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.rest.link_timeout, 0.8);
  EXPECT_DOUBLE_EQ(c.rest.request_timeout, 0.3);
  EXPECT_DOUBLE_EQ(c.rest.resend_hz, 25);
  EXPECT_DOUBLE_EQ(c.safety.max_angular_speed, 2.0);
  const RobotConfig d = load(writeScene("  driver: sim\n"));
  EXPECT_DOUBLE_EQ(d.rest.link_timeout, 0.5);
  EXPECT_FALSE(d.rest.poll_distance_sensors);
  const RobotConfig e = load(writeScene("  rest: {poll_distance_sensors: true, distance_sensor_range: 0.4}\n"));
  EXPECT_TRUE(e.rest.poll_distance_sensors);
  EXPECT_DOUBLE_EQ(e.rest.distance_sensor_range, 0.4);
  EXPECT_NO_THROW(validate(d.safety));
}

TEST(RobotConfig, ATypoCannotRemoveTheSpeedCap) {
  std::string file;
  const std::string msg = refusal("  max_speed: 1e6\n", &file);
  EXPECT_NE(msg.find(file), std::string::npos) << msg;
  EXPECT_NE(msg.find("robot.max_speed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("robot.max_speed: must be in (0, 1] m/s (got 1e+06)"), std::string::npos) << msg;
  EXPECT_NE(refusal("  max_speed: 1.01\n"), "");
  EXPECT_EQ(refusal("  max_speed: 1.0\n"), "");  // the physical limit itself is allowed
}

TEST(RobotConfig, EveryNumberOutsideItsBoundsIsRefusedNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"  max_speed: .nan\n", "robot.max_speed"},
      {"  max_speed: -0.2\n", "robot.max_speed"},
      {"  safety: {max_angular_speed: 10}\n", "robot.safety.max_angular_speed"},
      {"  safety: {max_linear_accel: 0}\n", "robot.safety.max_linear_accel"},
      {"  safety: {max_angular_accel: 1e9}\n", "robot.safety.max_angular_accel"},
      {"  safety: {command_timeout: 60}\n", "robot.safety.command_timeout"},
      {"  safety: {state_timeout: .inf}\n", "robot.safety.state_timeout"},
      {"  rest: {link_timeout: 0}\n", "robot.rest.link_timeout"},
      {"  rest: {link_timeout: 100}\n", "robot.rest.link_timeout"},
      {"  rest: {request_timeout: -1}\n", "robot.rest.request_timeout"},
      {"  rest: {resend_hz: 1e9}\n", "robot.rest.resend_hz"},
      {"  rest: {resend_hz: 0.5}\n", "robot.rest.resend_hz"},
      {"  rest: {odometry_hz: -1}\n", "robot.rest.odometry_hz"},
      {"  rest: {connect_timeout: 1e-300}\n", ""},  // tiny but > 0: accepted
      {"  rest: {backoff_initial: 1, backoff_max: 0.5}\n", "robot.rest.backoff_initial"},
      {"  rest: {failures_failed: 100000}\n", "robot.rest.failures_failed"},
      {"  rest: {failures_degraded: 3, failures_failed: 2}\n", "robot.rest.failures_failed"},
      {"  rest: {distance_sensor_range: 0}\n", "robot.rest.distance_sensor_range"},
      {"  rest: {power_hz: -1}\n", "robot.rest.power_hz"},
      {"  rest: {power_hz: 5000}\n", "robot.rest.power_hz"},
      {"  rest: {distance_sensor_range: 50}\n", "robot.rest.distance_sensor_range"},
      {"  rest: {poll_distance_sensors: maybe}\n", "robot.rest.poll_distance_sensors"},
  };
  for (const auto& [yaml, key] : cases) {
    const std::string msg = refusal(yaml);
    if (std::string(key).empty()) {
      EXPECT_EQ(msg, "") << yaml;
      continue;
    }
    EXPECT_NE(msg.find(key), std::string::npos) << yaml << " -> '" << msg << "'";
  }
}

TEST(SafetyBounds, TheSafetyLayerRefusesLimitsBeyondTheRobot) {
  SafetyParams p;
  p.max_speed = 2.0;
  try {
    validate(p);
    FAIL() << "max_speed 2 m/s accepted";
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed"), std::string::npos) << e.what();
  }
  p = {};
  p.max_angular_speed = SafetyBounds::kMaxAngularSpeed * 1.5;
  EXPECT_THROW(validate(p), cp::InputError);
  EXPECT_NO_THROW(validate(SafetyParams{}));
}

TEST(RobotConfig, AnUndeclaredRestOrSafetyKeyNamesTheNearestOne) {
  std::string msg = refusal("  rest: {link_timout: 0.8}\n");
  EXPECT_NE(msg.find("robot.rest.link_timout: unknown key (did you mean 'link_timeout'?)"), std::string::npos) << msg;
  msg = refusal("  safety: {stop_on_bumpr: false}\n");
  EXPECT_NE(msg.find("robot.safety.stop_on_bumpr: unknown key (did you mean 'stop_on_bumper'?)"), std::string::npos) << msg;
  msg = refusal("  driver: robotino\n");
  EXPECT_NE(msg.find("robot.driver: must be one of robotino_rest, sim, none (got 'robotino')"), std::string::npos) << msg;
}

TEST(RobotConfig, EveryDefaultLiesInItsDeclaredRange) {
  EXPECT_NO_THROW(cp::checkDeclared(RestParams{}, restParamDecls(), "robot.rest"));
  EXPECT_NO_THROW(cp::checkDeclared(SafetyParams{}, safetyParamDecls(), "robot.safety"));
}

TEST(RobotConfig, TheFormatsTablesAreTheDeclarations) {
  cp::test::expectFormatsTable("robot", "robotParamsMarkdownTable_robot", robotParamsMarkdownTable("robot"));
  cp::test::expectFormatsTable("robot.rest", "robotParamsMarkdownTable_rest", robotParamsMarkdownTable("rest"));
  cp::test::expectFormatsTable("robot.safety", "robotParamsMarkdownTable_safety", robotParamsMarkdownTable("safety"));
}
