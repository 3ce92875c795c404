// `corridor_push robot status` / `robot jog` (docs/cli.md): check a robot
// before a run, and drive it briefly. Only options: the jog (driver, safety
// layer, stop guard, dead-man switch, its control loop) is robot_io::jogRobot.
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/errors.hpp"
#include "core/logging.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/jog.hpp"
#include "robot_io/robot_config.hpp"
#include "robot_io/robotino_client.hpp"

namespace cp::app {
namespace {

struct RobotOptions {
  CommonOptions common;
  std::string url;
  bool json = false;
  double vx = 0.0, vy = 0.0, wz = 0.0;
  double duration = 1.0;
  double rate = 50.0;
  double connect_wait = 1.0;
};

/// Scene robot section (if --config) with --url on top.
robot_io::RobotConfig robotConfig(const RobotOptions& o) {
  robot_io::RobotConfig c;
  // The one validating load: a misspelt key anywhere in the scene is refused as by `sim`.
  if (!o.common.config.empty()) c = pipeline::loadScene(o.common.config, pipeline::SceneUse::Tool).robot;
  if (!o.url.empty()) c.rest.url = o.url;
  if (c.rest.url.empty())
    throw InputError("--url: no robot URL (pass --url http://HOST[:PORT] or set robot.url in --config)");
  robot_io::parseRobotinoUrl(c.rest.url);  // InputError naming the value
  return c;
}

int runStatus(const RobotOptions& o) {
  setupLogging(o.common.log_level);
  const robot_io::RobotConfig c = robotConfig(o);
  robot_io::ClientParams cp;
  cp.connect_timeout = c.rest.connect_timeout;
  cp.read_timeout = c.rest.read_timeout;
  cp.request_timeout = c.rest.request_timeout;  // a trickling robot cannot hold us
  cp.sid = c.rest.sid;
  robot_io::RobotinoClient client(robot_io::parseRobotinoUrl(c.rest.url), cp);
  std::string err;
  const auto odom = client.getOdometry(err);
  if (!odom) throw RuntimeFault("robot " + c.rest.url + " unreachable: " + err);
  std::string bump_err, dist_err, power_err;
  const auto bumper = client.getBumper(bump_err);
  const auto distances = client.getDistances(dist_err);
  const auto power = client.getPower(power_err);
  if (o.json) {
    nlohmann::json j;
    j["url"] = c.rest.url;
    j["odometry"] = {odom->x, odom->y, odom->phi, odom->vx, odom->vy, odom->omega, odom->seq};
    j["bumper"] = bumper ? nlohmann::json(*bumper) : nlohmann::json(nullptr);
    j["distances"] = distances ? nlohmann::json(*distances) : nlohmann::json(nullptr);
    if (power)
      j["battery"] = {{"voltage", power->voltage}, {"current", power->current},
                      {"battery_low", power->battery_low}};
    else
      j["battery"] = nullptr;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("robot     %s: reachable\n", c.rest.url.c_str());
    std::printf("odometry  x %.3f m  y %.3f m  phi %.3f rad  v (%.3f, %.3f) m/s  omega %.3f rad/s  seq %ld\n",
                odom->x, odom->y, odom->phi, odom->vx, odom->vy, odom->omega, odom->seq);
    if (bumper)
      std::printf("bumper    %s\n", *bumper ? "PRESSED" : "released");
    else
      std::printf("bumper    unavailable (%s)\n", bump_err.c_str());
    if (distances) {
      std::printf("distances");
      for (double d : *distances) std::printf(" %.2f", d);
      std::printf(" m\n");
    } else {
      std::printf("distances unavailable (%s)\n", dist_err.c_str());
    }
    if (power)
      std::printf("battery   %.1f V  %.2f A%s\n", power->voltage, power->current,
                  power->battery_low ? "  LOW" : "");
    else
      std::printf("battery   unavailable (%s)\n", power_err.c_str());
  }
  return kExitOk;
}

int runJog(const RobotOptions& o) {
  setupLogging(o.common.log_level);
  for (const auto& [name, v] : {std::pair{"--vx", o.vx}, {"--vy", o.vy}, {"--wz", o.wz}})
    if (!std::isfinite(v)) throw InputError(std::string(name) + ": not a finite number");
  if (!(o.duration >= 0.0) || o.duration > 60.0)
    throw InputError("--for: must be within 0..60 s (got " + std::to_string(o.duration) + ")");
  if (!(o.rate >= 10.0) || o.rate > 200.0)
    throw InputError("--rate: must be within 10..200 Hz (got " + std::to_string(o.rate) + ")");
  const robot_io::RobotConfig c = robotConfig(o);
  const robot_io::JogResult r = robot_io::jogRobot(c, {Twist2{o.vx, o.vy, o.wz}, o.duration, o.rate}, o.connect_wait);
  if (r.interrupted) return kExitTaskFailed;
  if (r.start && r.end)
    std::printf("jog done: odometry moved (%.3f, %.3f) m, %.3f rad\n", r.end->x - r.start->x, r.end->y - r.start->y,
                r.end->phi - r.start->phi);
  else
    std::printf("jog done (no odometry)\n");
  return kExitOk;
}

Registration reg{"robot", [](CLI::App& parent) {
                   auto o = std::make_shared<RobotOptions>();
                   auto* robot = parent.add_subcommand("robot", "check or jog the robot (Robotino REST)");
                   robot->require_subcommand(1);
                   auto* status = robot->add_subcommand("status", "odometry, bumper, distances, battery");
                   auto* jog = robot->add_subcommand(
                       "jog", "drive briefly (robot frame, through the safety limits), then stop; "
                              "exit 1 when interrupted by SIGINT/SIGTERM, 3 when the robot is unreachable");
                   for (auto* c : {status, jog}) {
                     addCommonOptions(*c, o->common, kConfigOption);
                     c->add_option("--url", o->url, "robot base URL (overrides the scene's robot.url)");
                   }
                   status->add_flag("--json", o->json, "one JSON object instead of text");
                   jog->add_option("--vx", o->vx, "m/s, forward");
                   jog->add_option("--vy", o->vy, "m/s, left");
                   jog->add_option("--wz", o->wz, "rad/s, counter-clockwise");
                   jog->add_option("--for", o->duration, "seconds to drive (at most 60)");
                   jog->add_option("--rate", o->rate, "Hz, command rate through the safety layer");
                   jog->add_option("--connect-wait", o->connect_wait,
                                   "seconds to wait for the robot to answer before giving up");
                   return [o, status, jog]() -> int {
                     if (status->parsed()) return runStatus(*o);
                     if (jog->parsed()) return runJog(*o);
                     return kExitBadInput;
                   };
                 }};

}  // namespace
}  // namespace cp::app
