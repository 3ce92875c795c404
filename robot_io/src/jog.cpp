#include "robot_io/jog.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "robot_io/dead_man_switch.hpp"
#include "robot_io/robotino_rest.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::robot_io {

JogResult jogRobot(const RobotConfig& c, const JogLoopParams& params, double connect_wait) {
  // How long a stop may take to be confirmed: one bounded request, plus slack.
  const double stop_wait = c.rest.request_timeout + 0.1;
  // Armed before anything moves; if this process dies (SIGSEGV, SIGKILL,
  // OOM), the supervisor sends the zeros. Disarmed only after a confirmed stop.
  const auto deadman = armDeadManSwitch(c.rest);
  RobotinoRestDriver driver(c.rest);
  StopGuard guard({&driver});
  if (!driver.waitConnected(connect_wait)) {
    const bool stopped = driver.stopAndWait(stop_wait);
    if (stopped) deadman->disarm();
    throw RuntimeFault("robot " + c.rest.url + " unreachable (" + driver.lastError() + ")" +
                       (stopped ? "" : "; the stop could not be delivered"));
  }
  // The first odometry can trail the first answered command; the safety
  // layer (state age) and the travelled distance both need it.
  if (c.rest.odometry_hz > 0.0) {
    const double until = monotonicNow() + connect_wait;
    while (!driver.odometry() && monotonicNow() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  SafetyLayer safety(driver, c.safety);
  JogResult result;
  result.start = driver.odometry();
  const Twist2& cmd = params.command;
  spdlog::info("jog: ({:.3f}, {:.3f}) m/s, {:.3f} rad/s for {:.2f} s (limits {:.2f} m/s, {:.2f} rad/s)", cmd.vx,
               cmd.vy, cmd.wz, params.duration, c.safety.max_speed, c.safety.max_angular_speed);
  JogLoopHooks hooks;
  hooks.now = [] { return monotonicNow(); };
  hooks.sleep_until = [](double until) {
    const double wait = until - monotonicNow();
    if (wait > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  };
  hooks.stop_requested = [] { return StopGuard::stopRequested(); };
  hooks.supervisor_lost = [&deadman] { return deadman->check(); };
  const JogOutcome outcome = runJogLoop(driver, safety, params, hooks);
  const bool zero_delivered = driver.stopAndWait(stop_wait);
  if (outcome.end == JogEnd::SupervisorLost) throw RuntimeFault("jog stopped: " + outcome.reason);
  // A confirmed stop ends the dead-man switch cleanly; otherwise it trips when
  // it goes out of scope and its supervisor sends zeros as well.
  if (zero_delivered) deadman->disarm();
  if (StopGuard::stopRequested()) {
    spdlog::warn("jog: interrupted by signal {}; robot stopped", StopGuard::signalNumber());
    result.interrupted = true;
    return result;
  }
  if (outcome.end == JogEnd::ConnectionFailed || !zero_delivered)
    throw RuntimeFault("robot " + c.rest.url + ": connection lost during jog (" + driver.lastError() + ")");
  if (c.rest.odometry_hz > 0.0)  // let the final odometry arrive
    std::this_thread::sleep_for(std::chrono::duration<double>(2.0 / c.rest.odometry_hz));
  result.end = driver.odometry();
  return result;
}

}  // namespace cp::robot_io
