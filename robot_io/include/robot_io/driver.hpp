#pragma once
// One interface for every robot the app can drive: the Robotino over REST and
// the in-process simulated robot. The controller never talks to a driver
// directly; it goes through robot_io::SafetyLayer.
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/moving_obstacles.hpp"

namespace cp::robot_io {

/// Health of the link to the robot, as the operator should read it.
enum class ConnectionState {
  Disconnected,  ///< nothing attempted yet, or the driver was shut down
  Connecting,    ///< requests sent, none answered yet
  Connected,     ///< the last requests were answered correctly
  Degraded,      ///< recent requests failed (timeout, HTTP error, bad JSON); still retrying
  Failed,        ///< many consecutive failures, or (REST) no command delivered for
                 ///< link_timeout; still retrying with backoff, recovers on success.
                 ///< A session stops on it (exit 3).
};

/// "disconnected", "connecting", "connected", "degraded", "failed".
const char* toString(ConnectionState s);

/// The robot's own odometry (Robotino: GET /data/odometry).
struct Odometry {
  double x = 0.0, y = 0.0, phi = 0.0;       ///< odometry frame, m and rad
  double vx = 0.0, vy = 0.0, omega = 0.0;   ///< robot frame, m/s and rad/s
  long seq = 0;                             ///< robot's sequence number
  double stamp = -1.0;                      ///< monotonic seconds when received (cp::monotonicNow)
};

/// The robot's distance sensors at one reading (Robotino: GET
/// /data/distancesensorarray, 9 infrared sensors around the rim).
struct RangeScan {
  std::vector<cp::RangeReading> readings;  ///< empty: no sensors, or none read yet
  double stamp = -1.0;                     ///< s when read (the driver's clock; < 0: never)
};

/// The robot's battery (Robotino: GET /data/powermanagement).
struct PowerState {
  double voltage = 0.0;  ///< V
  double current = 0.0;  ///< A
  bool battery_low = false;  ///< the robot's own verdict (it shuts down soon after)
  double stamp = -1.0;       ///< s when read (the driver's clock; < 0: not by a driver)
};

class Driver {
 public:
  virtual ~Driver() = default;
  /// Sets the command (robot frame). Never blocks the control loop: the
  /// transmission happens elsewhere (a sender thread for REST). A driver does
  /// not latch stops: a later non-zero command moves the robot again.
  virtual void sendVelocity(const cp::Twist2& robot_frame) = 0;
  /// Zeros now, and keeps sending zeros briefly so that a lost packet cannot
  /// leave the robot moving. Never blocks.
  virtual void stop() = 0;
  /// Like stop(), then waits up to timeout_s until a zero command was
  /// delivered (acknowledged by the robot). For exit paths, not for the
  /// control loop. Returns true when a zero was delivered.
  virtual bool stopAndWait(double timeout_s) {
    (void)timeout_s;
    stop();
    return true;
  }
  /// The latest odometry received, if any (check `stamp` for its age).
  virtual std::optional<Odometry> odometry() = 0;
  /// The latest bumper reading (false until one was received).
  virtual bool bumper() = 0;
  /// The latest distance sensor reading with its stamp, taken together.
  /// A robot without sensors (or not polling them) gives an empty scan.
  virtual RangeScan rangeScan() { return {}; }
  /// The readings and the stamp of rangeScan() (two calls may see two scans).
  std::vector<cp::RangeReading> ranges() { return rangeScan().readings; }
  /// The latest battery reading; nullopt for a robot that reports none (or
  /// before the first reading).
  virtual std::optional<PowerState> power() { return std::nullopt; }
  double rangesStamp() { return rangeScan().stamp; }
  virtual ConnectionState state() const = 0;
  /// The most recent error, empty when none occurred since the last success.
  virtual std::string lastError() const = 0;
};

}  // namespace cp::robot_io
