#pragma once
// The control loop of `corridor_push robot jog`: one command (robot frame)
// sent through the safety layer at a fixed rate for a fixed time, ended early
// by a failed link, a lost dead-man supervisor or a stop request, and always
// by a latched stop of the safety layer (which zeros the driver). The clock,
// the stop request and the supervisor check come from the caller: the
// monotonic clock, StopGuard and DeadManSwitch::check in `jogRobot`, a
// simulated clock in a test.
#include <functional>
#include <optional>
#include <string>

#include "core/geometry.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::robot_io {

struct JogLoopParams {
  cp::Twist2 command;     ///< robot frame, m/s and rad/s (the safety layer limits it)
  double duration = 1.0;  ///< s of driving
  double rate = 50.0;     ///< Hz, commands through the safety layer
};

struct JogLoopHooks {
  std::function<double()> now;                    ///< monotonic seconds (odometry stamps are on it)
  std::function<void(double until)> sleep_until;  ///< waits until that time of now()
  std::function<bool()> stop_requested;           ///< SIGINT / SIGTERM
  /// The dead-man supervisor's check: why it is lost, or nullopt.
  std::function<std::optional<std::string>()> supervisor_lost;
};

enum class JogEnd {
  Finished,          ///< the duration passed
  ConnectionFailed,  ///< the driver's link failed
  SupervisorLost,    ///< nothing would zero the robot should this process die
  Interrupted,       ///< stop_requested()
};

struct JogOutcome {
  JogEnd end = JogEnd::Finished;
  std::string reason;  ///< the safety layer's stop reason ("jog finished", "connection failed", the supervisor's)
};

/// Runs the loop; on return the safety layer is stopped (latched, driver
/// zeroed). A command whose odometry is older than the safety layer's
/// state_timeout (or that has none) is sent as zero by the safety layer.
JogOutcome runJogLoop(Driver& driver, SafetyLayer& safety, const JogLoopParams& params, const JogLoopHooks& hooks);

}  // namespace cp::robot_io
