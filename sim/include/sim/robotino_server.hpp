#pragma once
// A simulated Festo Robotino behind its REST API (docs/formats.md): the same
// paths the real robot serves (its onboard camera as /cam0), plus a stream of
// that camera as /cam0.mjpg and the overhead camera as /overhead.jpg and
// /overhead.mjpg. Like the real robot it stops by itself when no velocity
// command arrived for command_timeout. It records what it received (for the
// driver tests: payloads, sid, command rate) and can inject faults (stop
// answering, HTTP 500, malformed JSON, slow answers).
//
// Paths: POST /data/omnidrive [vx,vy,omega]; GET /data/odometry
// [x,y,phi,vx,vy,omega,seq]; GET /data/bumper {"value": bool};
// GET /data/distancesensorarray [9 numbers]; GET /data/powermanagement
// {"voltage","current","batteryLow"}; GET /cam0 JPEG (image/jpeg, as the
// Robotino); GET /cam0.mjpg multipart/x-mixed-replace stream; GET
// /overhead.jpg JPEG; GET /overhead.mjpg stream; a camera the backend does
// not have is a 404 with a text body naming it. GET /sim/time
// {"time": s} the simulated world time (404 when the backend has no clock).
// GET /sim/objects (a corridor_push extension, the truth for process tests):
// {"objects": [{"index", "x", "y", "yaw", "centre": [x, y], "radius",
// "removed"}, ...]}, every object of the world (404 without one).
// GET /sim/cameras (a corridor_push extension, not the Robotino's API): the
// cameras served, {"cameras": [{"mount": "overhead", "stream":
// "/overhead.mjpg", "still": "/overhead.jpg"}, {"mount": "onboard", "stream":
// "/cam0.mjpg", "still": "/cam0"}]}, only those the backend has; paths
// relative to the server's URL, so they hold under any address it is reached by.
//
// Every connection is served by a thread of its own (up to max_connections;
// more wait for one to end), so long-lived camera streams and idle
// keep-alive connections never take the thread a command needs. Idle
// keep-alive connections are closed after keep_alive_timeout.
#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace cp::sim {

/// A simulated world's movers as the truth has them (GET /sim/movers):
/// how many, their contacts with the robot or the object (mover_contacts.hpp)
/// and the smallest gap, since the server started.
struct MoverTruth {
  int movers = 0;
  int contacts = 0;
  double min_gap_m = std::numeric_limits<double>::infinity();  ///< infinite: no mover seen
};

/// One object of a simulated world as the truth has it (GET /sim/objects):
/// its index in the world (a room scene's `objects:` order), body origin and
/// heading, bounding-circle centre and radius, and whether a receptacle took
/// it away (it keeps the pose it had then).
struct ObjectTruth {
  int index = 0;
  Pose2 pose;
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  bool removed = false;
};

/// What the server serves. Every method may be called from several server
/// threads at once: implementations must be thread-safe.
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  /// Called by POST /data/omnidrive (and with zeros by the command watchdog).
  virtual void setVelocity(const cp::Twist2& robot_frame) = 0;
  /// [x, y, phi, vx, vy, omega, seq] like the Robotino.
  virtual std::array<double, 7> odometry() = 0;
  virtual bool bumper() = 0;
  /// The 9 infrared distance sensors, metres.
  virtual std::vector<double> distances() = 0;
  /// A JPEG from the onboard camera; empty when there is none (404).
  virtual std::vector<unsigned char> cameraJpeg() = 0;
  /// A JPEG of the overhead camera; empty when there is none (404).
  virtual std::vector<unsigned char> overheadJpeg() = 0;
  /// The simulated world time in seconds, for process tests that measure
  /// simulated rather than wall time (GET /sim/time); nullopt: no clock (404).
  virtual std::optional<double> simTime() { return std::nullopt; }
  /// The movers' truth (GET /sim/movers); nullopt: no simulated world (404).
  virtual std::optional<MoverTruth> moverTruth() { return std::nullopt; }
  /// Every object's truth (GET /sim/objects); nullopt: no simulated world (404).
  virtual std::optional<std::vector<ObjectTruth>> objectTruth() { return std::nullopt; }
  /// Whether the backend has each camera (GET /sim/cameras lists those it
  /// has); by default whether it gives a frame now.
  virtual bool hasOnboardCamera() { return !cameraJpeg().empty(); }
  virtual bool hasOverheadCamera() { return !overheadJpeg().empty(); }
};

/// Faults the server can inject, for tests of the driver.
enum class ServerFault {
  None,
  NoAnswer,       ///< accept requests, never answer (held until the fault ends); commands not applied
  Http500,        ///< answer 500 to everything; commands not applied
  MalformedJson,  ///< GET data paths answer truncated JSON; commands are still applied
  Slow,           ///< answer every request after slow_delay; commands applied late
};
const char* toString(ServerFault f);

struct RobotinoServerParams {
  /// Address to bind. Loopback by default: the simulated robot is not for the network.
  std::string host = "127.0.0.1";
  /// TCP port; 0 picks a free one (see port()).
  int port = 0;
  /// s. The real robot's habit: zero velocity when no command arrived for this long.
  double command_timeout = 0.3;
  /// s. How often the command watchdog looks.
  double watchdog_period = 0.01;
  /// Hz. Frame rate of the streams /overhead.mjpg and /cam0.mjpg.
  double mjpeg_fps = 10.0;
  /// s. Delay of every answer under ServerFault::Slow.
  double slow_delay = 0.5;
  /// s. Longest time a request is held under ServerFault::NoAnswer.
  double no_answer_hold = 5.0;
  /// Most connections served at once, each by its own thread (camera
  /// streams, held requests under NoAnswer and idle keep-alive connections
  /// each take one); further connections wait until one ends.
  int max_connections = 512;
  /// s. An idle keep-alive connection is closed after this long.
  int keep_alive_timeout = 1;
  /// Most command receipt times kept for rate measurement (oldest dropped).
  std::size_t max_recorded_commands = 100000;
  /// Battery voltage reported by /data/powermanagement, V.
  double battery_voltage = 24.0;
  /// V: /data/powermanagement says batteryLow below it (a 24 V Robotino pack
  /// is low near 22 V).
  double battery_low_below = 22.0;
};

/// One applied velocity command, as received.
struct ReceivedCommand {
  cp::Twist2 twist;
  double stamp = 0.0;       ///< monotonic seconds at receipt
  std::string sid;          ///< the ?sid= query parameter ("" when absent)
  std::string body;         ///< the raw request body
  std::string content_type; ///< the request's Content-Type header
};

class RobotinoServer {
 public:
  /// `backend` must outlive the server. Throws cp::InputError on bad params.
  explicit RobotinoServer(RobotBackend& backend, RobotinoServerParams params = {});
  /// Stops serving (zeros the backend first).
  ~RobotinoServer();
  RobotinoServer(const RobotinoServer&) = delete;
  RobotinoServer& operator=(const RobotinoServer&) = delete;

  /// Binds host:port and serves on a background thread. Throws
  /// cp::RuntimeFault when the address cannot be bound. After stop(), start()
  /// binds the same port again (a robot coming back).
  void start();
  /// Stops serving and closes the port; zeros the backend (no commands arrive).
  void stop();
  bool running() const;
  int port() const;         ///< the bound port (valid after start())
  std::string url() const;  ///< "http://host:port"

  void setFault(ServerFault fault);
  /// Camera-only fault: while stalled, the streams (/overhead.mjpg,
  /// /cam0.mjpg) keep their connection but send no frames and the single
  /// frames (/overhead.jpg, /cam0) answer 503, as a camera whose stream
  /// hangs; robot commands and odometry are unaffected.
  void setCameraStalled(bool stalled);
  ServerFault fault() const;

  // --- what was received ---
  std::optional<ReceivedCommand> lastCommand() const;
  /// Receipt times of every applied command, oldest first.
  std::vector<double> commandTimes() const;
  std::size_t commandCount() const;      ///< applied commands
  std::size_t rejectedCount() const;     ///< POSTs with a bad body (answered 400)
  std::size_t requestCount() const;      ///< every request, faults included
  long watchdogStops() const;            ///< times the command watchdog zeroed the robot
  /// Forgets the recorded commands and counters (not the fault).
  void clearRecord();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::sim
