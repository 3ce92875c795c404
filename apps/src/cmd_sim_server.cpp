// `corridor_push sim-server`: the simulated world in real time behind the
// Robotino REST paths (docs/formats.md), bound to loopback by default, with the
// overhead camera as /overhead.jpg and /overhead.mjpg and the list of its
// cameras as /sim/cameras, the scene's movers in the world, its cameras, the
// distance sensors and the bumper; it prints every URL it serves. Only options:
// the room is built in pipeline (sceneServedRoom) or sim (emptyFloorRoom) and
// served by sim::serveRoom.

#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <string>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/errors.hpp"
#include "core/logging.hpp"
#include "pipeline/sim_server_room.hpp"
#include "robot_io/stop_guard.hpp"
#include "sim/room_server.hpp"
#include "sim/served_room.hpp"

namespace cp::app {
namespace {

struct SimServerOptions {
  CommonOptions common;
  sim::RoomServerParams serve;
  bool no_camera = false;
  bool empty = false;
  std::string odometry_fault = "none";  // fault injection: jump | freeze | backwards
};

/// The scene's room (--config, else the embedded scene), or the empty floor.
std::unique_ptr<sim::ServedRoom> buildRoom(const SimServerOptions& o) {
  if (o.empty) {
    if (!o.common.config.empty()) throw InputError("--empty and --config exclude each other");
    return sim::emptyFloorRoom();
  }
  std::filesystem::path file = o.common.config;
  if (file.empty() && std::filesystem::exists(defaultScenePath())) file = defaultScenePath();
  if (!file.empty()) return pipeline::sceneServedRoom(file, !o.no_camera);
  return sim::emptyFloorRoom();
}

int runSimServer(SimServerOptions o) {
  setupLogging(o.common.log_level);
  if (o.serve.port < 0 || o.serve.port > 65535)
    throw InputError("--port: must be within 0..65535 (got " + std::to_string(o.serve.port) + ")");
  if (!(o.serve.duration >= 0.0)) throw InputError("--for: must be >= 0 (0 = until SIGINT/SIGTERM)");
  if (o.serve.host != "127.0.0.1" && o.serve.host != "localhost" && o.serve.host != "::1")
    spdlog::warn("sim-server: binding {} exposes the simulated robot beyond this machine", o.serve.host);

  const std::unique_ptr<sim::ServedRoom> room = buildRoom(o);
  o.serve.odometry_fault = sim::parseOdometryFault(o.odometry_fault, "--odometry-fault");
  robot_io::StopGuard guard;  // SIGINT/SIGTERM end the serving loop
  sim::serveRoom(*room, o.serve, &robot_io::StopGuard::stopRequested);
  return kExitOk;
}

Registration reg{"sim-server", [](CLI::App& parent) {
                   auto o = std::make_shared<SimServerOptions>();
                   auto* cmd = parent.add_subcommand(
                       "sim-server", "serve a simulated Robotino REST API and its overhead camera on loopback");
                   addCommonOptions(*cmd, o->common, kConfigOption);
                   cmd->add_option("--host", o->serve.host, "address to bind");
                   cmd->add_option("--port", o->serve.port, "TCP port (0 = any free port, printed)");
                   cmd->add_option("--command-timeout", o->serve.command_timeout,
                                   "s without a command after which the robot stops");
                   cmd->add_option("--for", o->serve.duration, "seconds to serve (0 = until SIGINT/SIGTERM)");
                   cmd->add_option("--fps", o->serve.fps, "overhead camera frames per second");
                   cmd->add_flag("--no-camera", o->no_camera, "do not render the overhead camera");
                   cmd->add_option("--stall-camera-at", o->serve.stall_camera_at,
                                   "fault injection: stall the camera stream this many seconds after start");
                   cmd->add_option("--stall-camera-for", o->serve.stall_camera_for,
                                   "fault injection: for this many seconds");
                   cmd->add_option("--odometry-fault", o->odometry_fault,
                                   "fault injection: none | jump (10 m along x) | freeze | backwards (seq)");
                   cmd->add_option("--odometry-fault-after", o->serve.odometry_fault_after,
                                   "fault injection: seconds after the first motion command");
                   cmd->add_flag("--empty", o->empty,
                                 "an empty floor with a 0.4 m box 0.8 m ahead, instead of the scene "
                                 "(default scene: --config, else the embedded data/scene.yaml)");
                   return [o]() -> int { return runSimServer(*o); };
                 }};

}  // namespace
}  // namespace cp::app
