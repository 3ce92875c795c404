#pragma once
// The last word before the robot moves: every command from the controller
// passes through SafetyLayer::apply, which limits speed and acceleration and
// turns stale input, a pressed bumper or a stop into zeros. Stops latch until
// clearStop(); the layer zeros the driver when it is destroyed.
#include <mutex>
#include <string>

#include "core/geometry.hpp"
#include "robot_io/driver.hpp"

namespace cp::robot_io {

struct SafetyParams {
  /// m/s. Limit on the linear speed |(vx, vy)|; the direction is kept.
  double max_speed = 0.3;
  /// rad/s. Limit on |wz|.
  double max_angular_speed = 1.5;
  /// m/s^2. Limit on the change of the linear velocity vector per second,
  /// speeding up and slowing down (safety zeros are not ramped).
  double max_linear_accel = 0.8;
  /// rad/s^2. Limit on the change of wz per second.
  double max_angular_accel = 3.0;
  /// s. A command older than this (apply with a command stamp, or no apply()
  /// call for this long, see watchdog()) is replaced by zeros.
  double command_timeout = 0.25;
  /// s. A state estimate older than this (state_age) gives zeros.
  double state_timeout = 0.3;
  /// A pressed bumper zeros the command.
  bool stop_on_bumper = true;
  /// A pressed bumper latches a stop (clearStop() to go on); otherwise the
  /// command is only zeroed while the bumper is pressed.
  bool bumper_latches = true;
};

/// Hard caps on SafetyParams: the Festo Robotino's physical limits (about
/// 1 m/s and 3 rad/s; its drive accelerates well below 5 m/s^2) and sane
/// watchdog times. A value beyond is refused (a typo such as max_speed 1e6
/// must not remove the speed limit).
struct SafetyBounds {
  static constexpr double kMaxSpeed = 1.0;          ///< m/s
  static constexpr double kMaxAngularSpeed = 3.0;   ///< rad/s
  static constexpr double kMaxLinearAccel = 5.0;    ///< m/s^2
  static constexpr double kMaxAngularAccel = 15.0;  ///< rad/s^2
  static constexpr double kMaxTimeout = 2.0;        ///< s, command_timeout and state_timeout
};

/// Throws cp::InputError naming the parameter unless every value is > 0 and
/// within SafetyBounds.
void validate(const SafetyParams& params);

/// Why the last apply() sent what it sent.
enum class SafetyVerdict {
  Passed,        ///< the command went out unchanged
  Limited,       ///< speed or acceleration limits changed it
  Stopped,       ///< a latched stop (operator, fault, bumper) is in force
  StaleCommand,  ///< the controller's command was too old
  StaleState,    ///< the state estimate was too old (or its age unknown)
  Bumper,        ///< the bumper is pressed
  NotFinite,     ///< the command had a NaN or infinity
  Halted,        ///< halt(): the collision monitor stopped the robot (not latched)
};
const char* toString(SafetyVerdict v);

class SafetyLayer {
 public:
  /// Throws cp::InputError naming the parameter (validate()).
  SafetyLayer(Driver& driver, const SafetyParams& params);
  /// Zeros the driver: the robot is never left moving on a normal exit.
  ~SafetyLayer();
  SafetyLayer(const SafetyLayer&) = delete;
  SafetyLayer& operator=(const SafetyLayer&) = delete;

  /// Limits `cmd` (robot frame), zeros it on stale input, bumper or a
  /// latched stop, sends the result to the driver and returns it. `now` is
  /// the monotonic time in seconds, `state_age` the age of the state estimate
  /// in seconds (negative or NaN counts as stale). Allocation-free.
  cp::Twist2 apply(const cp::Twist2& cmd, double now, double state_age);
  /// Same, with the time the controller computed `cmd` (command_timeout).
  cp::Twist2 apply(const cp::Twist2& cmd, double cmd_stamp, double now, double state_age);

  /// Zeros the robot at once, without the deceleration ramp and without
  /// latching: the collision monitor's stop (its stop zone already allows
  /// for braking at max_linear_accel). The next apply() ramps up from zero.
  cp::Twist2 halt(double now);

  /// Call periodically from a thread other than the control loop (or from the
  /// loop between blocking waits): zeros the driver when apply() was not
  /// called for command_timeout. Returns true when it zeroed.
  bool watchdog(double now);

  /// Latched stop asked for by the operator (key press, signal).
  void operatorStop(const std::string& why);
  /// Latched stop for any other reason (fault, end of task).
  void stop(const std::string& why);
  bool stopped() const;
  /// "operator: <why>", "bumper", or the reason given to stop(); empty when
  /// not stopped. The first reason is kept when several stops follow.
  std::string stopReason() const;
  /// Releases a latched stop; the next command ramps up from zero.
  void clearStop();

  SafetyVerdict lastVerdict() const;
  const SafetyParams& params() const { return params_; }

 private:
  cp::Twist2 sendZero(double now, SafetyVerdict why);
  /// `expected`: a planned stop (end of task) logs at info, others warn.
  void latch(const std::string& reason, bool expected);

  Driver& driver_;
  SafetyParams params_;
  mutable std::mutex mutex_;
  cp::Twist2 last_sent_;
  double last_apply_ = -1.0;  // < 0: never
  bool stopped_ = false;
  std::string reason_;
  SafetyVerdict verdict_ = SafetyVerdict::Passed;
};

}  // namespace cp::robot_io
