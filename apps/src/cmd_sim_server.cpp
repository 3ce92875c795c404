// `corridor_push sim-server`: the simulated world in real time behind the
// Robotino REST paths (docs/formats.md), bound to loopback by default, with the
// overhead camera as /overhead.jpg and /overhead.mjpg and the list of its
// cameras as /sim/cameras, the scene's movers in the world, its cameras, the
// distance sensors and the bumper; it prints every URL it serves. Only wiring: the
// server and the real-time backend live in sim.

#include <spdlog/spdlog.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "core/logging.hpp"
#include "sim/object_set.hpp"
#include "sim/odometry_fault.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/robotino_server.hpp"
#include "sim/robotino_world_backend.hpp"
#include "sim/world.hpp"
#include "robot_io/stop_guard.hpp"
#include "planning/map_io.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"

namespace cp::app {
namespace {

struct SimServerOptions {
  CommonOptions common;
  std::string host = "127.0.0.1";
  int port = 8080;
  double command_timeout = 0.3;
  double duration = 0.0;
  double fps = 10.0;
  bool no_camera = false;
  bool empty = false;
  double stall_camera_at = -1.0;   // fault injection: s after start
  double stall_camera_for = 0.0;   // s
  std::string odometry_fault = "none";  // fault injection: jump | freeze | backwards
  double odometry_fault_after = 1.0;    // s after the first motion command
};

/// Everything the backend serves, kept alive for the server's lifetime.
struct SimulatedRoom {
  OccupancyGrid map;
  bool has_map = false;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::OverheadRenderer> renderer;
  std::unique_ptr<sim::OnboardRenderer> onboard;  ///< the scene's camera on the robot (/cam0), if any
  double onboard_fps = 10.0;
  double overhead_latency = 0.0;  ///< s, the scene cameras' `latency`: their frames are served this late
  double onboard_latency = 0.0;
};

/// No scene: an empty floor, the robot at the origin, a box 0.8 m ahead.
void emptyFloor(SimulatedRoom& room) {
  sim::ObjectSpec box;
  box.name = "default_box";
  box.description = "0.4 m box, 3 kg (sim-server default)";
  box.parts = {sim::makeBoxPart(0.4, 0.4)};
  box.mass = 3.0;
  sim::finalizeObjectSpec(box, "sim-server default object");
  room.world = std::make_unique<sim::World>(sim::WorldParams{}, box, nullptr, Pose2{0, 0, 0},
                                            Pose2{0.8, 0, 0}, 1);
  spdlog::info("sim-server: no scene, an empty floor with a 0.4 m box at (0.8, 0)");
}

void fromScene(SimulatedRoom& room, const std::filesystem::path& file, bool camera) {
  // The same room as `sim` and `demo` (pipeline::makeSimulatedRoom).
  const pipeline::Scene scene = pipeline::loadScene(file);
  auto sim_room = pipeline::makeSimulatedRoom(scene, camera);
  room.map = std::move(sim_room->map);
  room.has_map = true;
  room.world = std::make_unique<sim::World>(scene.sim.world, *sim_room->object, &room.map, scene.sim.robot_start,
                                            pipeline::bodyOriginFor(*sim_room->object, scene.sim.object_start),
                                            scene.sim.seed);
  // The scene's people and robots walk here too (and are drawn by its cameras).
  pipeline::addSceneMovers(scene, *room.world);
  if (sim_room->renderer) {
    room.renderer = std::move(sim_room->renderer);
    room.renderer->setMap(&room.map);
  }
  // A camera on the robot in the scene (camera.mount: onboard, or one of
  // `cameras:`): served as /cam0 and /cam0.mjpg, as a Robotino serves its own.
  room.onboard = std::move(sim_room->onboard);
  room.onboard_fps = scene.sim.onboard_fps;
  if (const pipeline::CameraSection* c = scene.overheadCamera()) room.overhead_latency = c->latency;
  if (const pipeline::CameraSection* c = scene.onboardCamera()) room.onboard_latency = c->latency;
  spdlog::info("sim-server: scene {} (object {}, {} mover(s))", file.string(), sim_room->object->name,
               scene.sim.movers.size());
}

void buildRoom(SimulatedRoom& room, const SimServerOptions& o) {
  if (o.empty) {
    if (!o.common.config.empty()) throw InputError("--empty and --config exclude each other");
    return emptyFloor(room);
  }
  std::filesystem::path file = o.common.config;
  if (file.empty() && std::filesystem::exists(defaultScenePath())) file = defaultScenePath();
  if (!file.empty()) return fromScene(room, file, !o.no_camera);
  emptyFloor(room);
}

/// Every URL the server answers, so an operator can copy any of them: the
/// robot's (for --robot-url), each camera's stream and still image (for
/// --camera, detect, calibrate) and the list `run` asks for its cameras.
/// The first line stays "sim-server: URL" (scripts and tests read it).
void printServedUrls(const std::string& url, const SimulatedRoom& room) {
  std::printf("sim-server: %s\n", url.c_str());
  std::printf("sim-server: robot (Robotino REST, --robot-url): %s  e.g. %s/data/odometry\n", url.c_str(), url.c_str());
  if (room.renderer)
    std::printf("sim-server: overhead camera: stream %s/overhead.mjpg  still %s/overhead.jpg\n", url.c_str(),
                url.c_str());
  if (room.onboard)
    std::printf("sim-server: onboard camera: stream %s/cam0.mjpg  still %s/cam0\n", url.c_str(), url.c_str());
  if (!room.renderer && !room.onboard) std::printf("sim-server: no camera\n");
  std::printf("sim-server: camera list (JSON): %s/sim/cameras\n", url.c_str());
  std::fflush(stdout);
}

bool stopRequested() {
  return robot_io::StopGuard::stopRequested();
}

int runSimServer(const SimServerOptions& o) {
  setupLogging(o.common.log_level);
  if (o.port < 0 || o.port > 65535)
    throw InputError("--port: must be within 0..65535 (got " + std::to_string(o.port) + ")");
  if (!(o.duration >= 0.0)) throw InputError("--for: must be >= 0 (0 = until SIGINT/SIGTERM)");
  if (o.host != "127.0.0.1" && o.host != "localhost" && o.host != "::1")
    spdlog::warn("sim-server: binding {} exposes the simulated robot beyond this machine", o.host);

  SimulatedRoom room;
  buildRoom(room, o);
  sim::WorldBackendParams bp;
  bp.overhead_fps = o.fps;
  bp.onboard_fps = room.onboard_fps;
  // Each camera's frames arrive its scene latency after their exposure, as
  // the operator's side (which back-dates them by it) expects.
  bp.overhead_latency = room.overhead_latency;
  bp.onboard_latency = room.onboard_latency;
  sim::RobotinoWorldBackend backend(*room.world, bp, room.renderer.get());
  if (room.onboard) backend.setOnboardCamera(room.onboard.get());
  sim::RobotinoServerParams sp;
  sp.host = o.host;
  sp.port = o.port;
  sp.command_timeout = o.command_timeout;
  sp.mjpeg_fps = o.fps;
  sim::OdometryFaultBackend served(backend, sim::parseOdometryFault(o.odometry_fault, "--odometry-fault"),
                                   o.odometry_fault_after);
  sim::RobotinoServer server(served, sp);  // its /sim/time is the backend's simulated clock
  robot_io::StopGuard guard;  // SIGINT/SIGTERM end the loop below
  backend.start();
  server.start();
  printServedUrls(server.url(), room);

  const double t0 = monotonicNow();
  bool stalled = false;
  while (!stopRequested() && (o.duration <= 0.0 || monotonicNow() - t0 < o.duration)) {
    const double t = monotonicNow() - t0;
    const bool stall = o.stall_camera_at >= 0.0 && t >= o.stall_camera_at && t < o.stall_camera_at + o.stall_camera_for;
    if (stall != stalled) {
      server.setCameraStalled(stall);
      spdlog::info("sim-server: camera stream {}", stall ? "stalled" : "resumed");
      stalled = stall;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  server.stop();
  backend.stop();
  Pose2 pose;
  backend.withWorld([&](const sim::World& w) { pose = w.robotPose(); });
  spdlog::info("sim-server: stopped; {} commands received; robot at ({:.3f}, {:.3f}, {:.3f})",
               server.commandCount(), pose.x, pose.y, pose.yaw);
  return kExitOk;
}

Registration reg{"sim-server", [](CLI::App& parent) {
                   auto o = std::make_shared<SimServerOptions>();
                   auto* cmd = parent.add_subcommand(
                       "sim-server", "serve a simulated Robotino REST API and its overhead camera on loopback");
                   addCommonOptions(*cmd, o->common, kConfigOption);
                   cmd->add_option("--host", o->host, "address to bind");
                   cmd->add_option("--port", o->port, "TCP port (0 = any free port, printed)");
                   cmd->add_option("--command-timeout", o->command_timeout,
                                   "s without a command after which the robot stops");
                   cmd->add_option("--for", o->duration, "seconds to serve (0 = until SIGINT/SIGTERM)");
                   cmd->add_option("--fps", o->fps, "overhead camera frames per second");
                   cmd->add_flag("--no-camera", o->no_camera, "do not render the overhead camera");
                   cmd->add_option("--stall-camera-at", o->stall_camera_at,
                                   "fault injection: stall the camera stream this many seconds after start");
                   cmd->add_option("--stall-camera-for", o->stall_camera_for,
                                   "fault injection: for this many seconds");
                   cmd->add_option("--odometry-fault", o->odometry_fault,
                                   "fault injection: none | jump (10 m along x) | freeze | backwards (seq)");
                   cmd->add_option("--odometry-fault-after", o->odometry_fault_after,
                                   "fault injection: seconds after the first motion command (default 1)");
                   cmd->add_flag("--empty", o->empty,
                                 "an empty floor with a 0.4 m box 0.8 m ahead, instead of the scene "
                                 "(default scene: --config, else the embedded data/scene.yaml)");
                   return [o]() -> int { return runSimServer(*o); };
                 }};

}  // namespace
}  // namespace cp::app
