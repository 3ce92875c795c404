#pragma once
// The Robotino REST driver (docs/formats.md, "Robotino REST API"). A sender
// thread owns one keep-alive connection and re-sends the current command at
// resend_hz while moving (the Robotino stops by itself when commands stop
// arriving); a poller thread owns a second connection and reads odometry and
// the bumper; a stopper thread sends stops on a fresh connection of its own
// when the sender is stuck in a request. The control loop only touches a
// mutex-protected slot, so it is never blocked by the network. Every request
// ends within request_timeout. Failures back off exponentially and show in
// state() and lastError(); the driver recovers by itself, but no successful
// command for link_timeout makes the state Failed (the caller stops).
#include <memory>
#include <string>

#include "robot_io/driver.hpp"

namespace cp::robot_io {

struct RestParams {
  /// Robot base URL, "http://host[:port]" (e.g. http://192.168.0.1). Only this
  /// host is ever contacted; redirects are not followed.
  std::string url;
  /// Robotino client id sent as ?sid= on every request; [A-Za-z0-9_-]+.
  std::string sid = "corridor_push";
  /// Hz. Re-send rate of the current command while moving; the Robotino
  /// needs >= 10 Hz to keep moving. Also the rate of zeros after a stop.
  double resend_hz = 20;
  /// s. TCP connect limit per attempt; keeps a dead host from stalling.
  double connect_timeout = 0.2;
  /// s. Limit on waiting for an answer; a slow robot counts as a failure.
  double read_timeout = 0.2;
  /// s. Overall limit per request (connect + the whole reply), however
  /// slowly the robot trickles its answer.
  double request_timeout = 0.4;
  /// s. No successful command for this long while commands are being sent
  /// makes the state Failed: the command channel is dead (a session stops,
  /// exit 3). A shorter outage shows as Degraded and recovers.
  double link_timeout = 0.5;
  /// Hz. Odometry (and bumper) polling rate; 0 disables polling.
  double odometry_hz = 20;
  /// Poll GET /data/bumper together with the odometry.
  bool poll_bumper = true;
  /// Poll GET /data/distancesensorarray (the 9 infrared sensors) together
  /// with the odometry: rangeScan(). Off by default (one more request per
  /// poll); the collision monitor needs it on a real robot.
  bool poll_distance_sensors = false;
  /// m, what the distance sensors see at most (Robotino: ~0.30 m); readings
  /// are clamped to it.
  double distance_sensor_range = 0.30;
  /// Hz, how often GET /data/powermanagement is read (power()); 0 = never.
  /// A failed read changes no link state: not every firmware serves it.
  double power_hz = 1.0;
  /// s. After a stop (or a zero command, or at start-up) zeros keep being
  /// sent this long, so one lost packet cannot leave the robot moving.
  double stop_zero_duration = 0.5;
  /// s. A non-zero command that sendVelocity() did not renew for this long
  /// is replaced by zeros: the control loop has hung, the robot must stop.
  double command_ttl = 0.5;
  /// s. First retry delay after a failed request; doubles per failure.
  double backoff_initial = 0.05;
  /// s. Upper bound of the retry delay (also bounds the resume delay after recovery).
  double backoff_max = 0.5;
  /// Consecutive failures on a channel that make the state Degraded.
  int failures_degraded = 1;
  /// Consecutive failures on a channel that make the state Failed.
  int failures_failed = 5;
};

/// Counters for tests, benchmarks and `robot status`.
struct RestStats {
  long commands_ok = 0;      ///< POST /data/omnidrive answered 2xx
  long commands_failed = 0;
  long zeros_ok = 0;         ///< of commands_ok, how many were zeros
  long polls_ok = 0;         ///< odometry reads parsed
  long polls_failed = 0;
  long fresh_stops_ok = 0;      ///< zeros delivered on the stop channel (sender stuck)
  long fresh_stops_failed = 0;
};

class RobotinoRestDriver : public Driver {
 public:
  /// Throws cp::InputError on an invalid URL or parameter (naming it).
  explicit RobotinoRestDriver(const RestParams& params);
  /// Sends zeros (waits up to request_timeout for delivery), then stops the
  /// threads (each ends within request_timeout).
  ~RobotinoRestDriver() override;

  void sendVelocity(const cp::Twist2& robot_frame) override;
  void stop() override;
  bool stopAndWait(double timeout_s) override;
  std::optional<Odometry> odometry() override;
  bool bumper() override;
  /// The latest distance sensor array (poll_distance_sensors), stamped at
  /// receipt (cp::monotonicNow); empty until one was read.
  RangeScan rangeScan() override;
  std::optional<PowerState> power() override;
  ConnectionState state() const override;
  std::string lastError() const override;

  RestStats stats() const;
  /// Blocks up to timeout_s until the state is Connected (true) or Failed (false).
  bool waitConnected(double timeout_s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The driver behind the common interface. Throws cp::InputError on an invalid URL.
std::unique_ptr<Driver> makeRobotinoRest(const RestParams& params);

/// Throws cp::InputError naming the parameter unless every value is within
/// its bounds (see RestBounds; thresholds 1..1000; a valid URL).
void validate(const RestParams& params);

/// The accepted range of each RestParams number (inclusive; timeouts > 0).
struct RestBounds {
  static constexpr double kMaxRateHz = 200.0;     ///< resend_hz, odometry_hz
  static constexpr double kMinResendHz = 1.0;
  static constexpr double kMaxTimeout = 5.0;      ///< s, every timeout and duration
  static constexpr int kMaxFailures = 1000;
  static constexpr double kMaxDistanceRange = 5.0;  ///< m, distance_sensor_range
};

}  // namespace cp::robot_io
