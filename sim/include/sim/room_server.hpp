#pragma once
// Serving a ServedRoom in real time: the world stepped by a
// RobotinoWorldBackend behind a RobotinoServer (the Robotino REST paths, the
// cameras, /sim/time, /sim/cameras), with the injected faults of
// `sim-server` (a stalled camera stream, wrong odometry), until the caller's
// stop request or the duration ends.
#include <functional>
#include <string>

#include "sim/odometry_fault.hpp"
#include "sim/served_room.hpp"

namespace cp::sim {

struct RoomServerParams {
  std::string host = "127.0.0.1";
  int port = 8080;               ///< 0: any free port (printed)
  double command_timeout = 0.3;  ///< s without a command after which the robot stops
  double duration = 0.0;         ///< s to serve; 0: until stop_requested()
  double fps = 10.0;             ///< overhead frames per second (rendered and streamed)
  double stall_camera_at = -1.0;  ///< fault injection: s after start; < 0: never
  double stall_camera_for = 0.0;  ///< s
  OdometryFault odometry_fault = OdometryFault::None;
  double odometry_fault_after = 1.0;  ///< s after the first motion command
  /// Called once with the server's URL when it serves (after the URLs are
  /// printed): how a caller that asked for port 0 learns the port.
  std::function<void(const std::string& url)> on_serving;
};

/// Every URL the server answers, so an operator can copy any of them: the
/// robot's (for --robot-url), each camera's stream and still image (for
/// --camera, detect, calibrate) and the list `run` asks for its cameras.
/// The first line stays "sim-server: URL" (scripts and tests read it).
void printServedUrls(const std::string& url, const ServedRoom& room);

/// Serves `room` until `stop_requested()` returns true (polled every 20 ms)
/// or `params.duration` has passed; prints the URLs once serving; logs the
/// commands received and the robot's final pose when it stops.
void serveRoom(ServedRoom& room, const RoomServerParams& params, const std::function<bool()>& stop_requested);

}  // namespace cp::sim
