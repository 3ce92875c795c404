#include "sim/room_server.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "core/clock.hpp"
#include "sim/robotino_server.hpp"
#include "sim/robotino_world_backend.hpp"

namespace cp::sim {

void printServedUrls(const std::string& url, const ServedRoom& room) {
  std::printf("sim-server: %s\n", url.c_str());
  std::printf("sim-server: robot (Robotino REST, --robot-url): %s  e.g. %s/data/odometry\n", url.c_str(), url.c_str());
  if (room.renderer)
    std::printf("sim-server: overhead camera: stream %s/overhead.mjpg  still %s/overhead.jpg\n", url.c_str(),
                url.c_str());
  if (room.onboard)
    std::printf("sim-server: onboard camera: stream %s/cam0.mjpg  still %s/cam0\n", url.c_str(), url.c_str());
  if (!room.renderer && !room.onboard) std::printf("sim-server: no camera\n");
  std::printf("sim-server: camera list (JSON): %s/sim/cameras\n", url.c_str());
  std::printf("sim-server: every object's true pose (JSON): %s/sim/objects\n", url.c_str());
  std::fflush(stdout);
}

void serveRoom(ServedRoom& room, const RoomServerParams& p, const std::function<bool()>& stop_requested) {
  WorldBackendParams bp;
  bp.overhead_fps = p.fps;
  bp.onboard_fps = room.onboard_fps;
  // Each camera's frames arrive its scene latency after their exposure, as
  // the operator's side (which back-dates them by it) expects.
  bp.overhead_latency = room.overhead_latency;
  bp.onboard_latency = room.onboard_latency;
  bp.after_step = room.after_step;
  RobotinoWorldBackend backend(*room.world, bp, room.renderer.get());
  if (room.onboard) backend.setOnboardCamera(room.onboard.get());
  RobotinoServerParams sp;
  sp.host = p.host;
  sp.port = p.port;
  sp.command_timeout = p.command_timeout;
  sp.mjpeg_fps = p.fps;
  OdometryFaultBackend served(backend, p.odometry_fault, p.odometry_fault_after);
  RobotinoServer server(served, sp);  // its /sim/time is the backend's simulated clock
  backend.start();
  server.start();
  printServedUrls(server.url(), room);
  if (p.on_serving) p.on_serving(server.url());

  const double t0 = monotonicNow();
  bool stalled = false;
  while (!stop_requested() && (p.duration <= 0.0 || monotonicNow() - t0 < p.duration)) {
    const double t = monotonicNow() - t0;
    const bool stall = p.stall_camera_at >= 0.0 && t >= p.stall_camera_at && t < p.stall_camera_at + p.stall_camera_for;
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
  backend.withWorld([&](const World& w) { pose = w.robotPose(); });
  spdlog::info("sim-server: stopped; {} commands received; robot at ({:.3f}, {:.3f}, {:.3f})",
               server.commandCount(), pose.x, pose.y, pose.yaw);
}

}  // namespace cp::sim
