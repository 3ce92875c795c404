#include "robot_io/jog_loop.hpp"

namespace cp::robot_io {

JogOutcome runJogLoop(Driver& driver, SafetyLayer& safety, const JogLoopParams& p, const JogLoopHooks& hooks) {
  const double period = 1.0 / p.rate;
  const double t0 = hooks.now();
  JogOutcome outcome;
  double next = t0;
  while (hooks.now() - t0 < p.duration) {
    if (hooks.stop_requested()) {
      outcome.end = JogEnd::Interrupted;
      break;
    }
    const double now = hooks.now();
    const auto odom = driver.odometry();
    safety.apply(p.command, now, odom ? now - odom->stamp : -1.0);
    if (driver.state() == ConnectionState::Failed) {
      outcome.end = JogEnd::ConnectionFailed;
      break;
    }
    if (const auto lost = hooks.supervisor_lost()) {  // nothing would zero the robot should we die
      outcome.end = JogEnd::SupervisorLost;
      outcome.reason = *lost;
      break;
    }
    next += period;
    hooks.sleep_until(next);
  }
  if (outcome.end == JogEnd::Finished && hooks.stop_requested()) outcome.end = JogEnd::Interrupted;
  if (outcome.end == JogEnd::ConnectionFailed) outcome.reason = "connection failed";
  if (outcome.end != JogEnd::SupervisorLost && outcome.end != JogEnd::ConnectionFailed) outcome.reason = "jog finished";
  safety.stop(outcome.reason);
  return outcome;
}

}  // namespace cp::robot_io
