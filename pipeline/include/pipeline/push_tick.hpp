#pragma once
// One control tick, the same for the robot, the simulator, a replay, the
// evaluation and the latency benchmark: the state goes to the skill, the
// skill's command through the safety layer to the driver, each stage timed.
#include "control/push_controller.hpp"
#include "pipeline/tick_state.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

struct TickOutcome {
  control::SkillOutput out;
  Twist2 sent;          ///< after the safety layer
  bool stale = false;   ///< the safety layer zeroed the command for stale state
};

class PushTick {
 public:
  /// `stale_timeout`: an object unseen for longer is "not visible" to the
  /// skill (the safety layer zeros the command at its own state_timeout).
  PushTick(control::PushController& controller, robot_io::SafetyLayer& safety, double stale_timeout);

  /// While robot or object are not yet seen: the robot is held still.
  Twist2 hold(const TickState& st);
  /// One tick of the push; fills st.times.skill_ms and send_ms.
  TickOutcome step(TickState& st, double object_radius);

 private:
  control::PushController& controller_;
  robot_io::SafetyLayer& safety_;
  double stale_timeout_;
};

/// The telemetry.csv row of a tick: estimates, the skill's internals (when
/// `out` is given), the command sent, the stage times.
TelemetryRow telemetryRow(const TickState& st, const control::SkillOutput* out, const Twist2& sent);

}  // namespace cp::pipeline
