#pragma once
// One control tick, the same for the robot, the simulator, a replay, the
// evaluation and the latency benchmark: the state goes to the skill, the
// skill's command through the collision monitor (people in the way: slow
// down or stop) and the safety layer to the driver, each stage timed.
#include "control/push_controller.hpp"
#include "pipeline/tick_state.hpp"
#include "planning/clearance_field.hpp"
#include "robot_io/collision_monitor.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

struct TickOutcome {
  control::SkillOutput out;
  Twist2 sent;          ///< after the safety layer
  bool stale = false;   ///< the safety layer zeroed the command for stale state
  /// The collision monitor's look at this tick (Clear with scale 1 when it is off).
  robot_io::MonitorResult monitor;
};

class PushTick {
 public:
  /// `stale_timeout`: an object unseen for longer is "not visible" to the
  /// skill (the safety layer zeros the command at its own state_timeout).
  PushTick(control::PushController& controller, robot_io::SafetyLayer& safety, double stale_timeout);

  /// The collision monitor's parameters and the robot's radius; without a
  /// call the monitor is off.
  void setMonitor(const robot_io::CollisionMonitorParams& params, double robot_radius);
  /// The corridor the push follows now (its stretch ahead of the object is
  /// a zone of the monitor); null: none. Must outlive the ticks using it.
  void setCorridor(const Corridor* corridor) { corridor_ = corridor; }
  /// The static obstacles' clearance (walls, columns; null: none): within
  /// `band` of one the skill's command slides along it instead of heading
  /// into it (robot_io/wall_slide.hpp). Must outlive the ticks using it.
  void setStaticRoom(const planning::ClearanceField* field, double band) { room_ = field, room_band_ = band; }

  /// While robot or object are not yet seen: the robot is held still.
  Twist2 hold(const TickState& st);
  /// One tick of the push; fills st.times.skill_ms and send_ms. A Stop of
  /// the monitor zeros the robot at once (SafetyLayer::halt), a Slowdown
  /// scales the command before the safety layer's limits.
  TickOutcome step(TickState& st, double object_radius);

 private:
  control::PushController& controller_;
  robot_io::SafetyLayer& safety_;
  double stale_timeout_;
  robot_io::CollisionMonitorParams monitor_;
  double robot_radius_ = 0.23;
  const Corridor* corridor_ = nullptr;
  const planning::ClearanceField* room_ = nullptr;
  double room_band_ = 0.0;
  Twist2 last_sent_;
  bool held_ = false;  ///< the monitor stopped the last tick
};

/// The telemetry.csv row of a tick: estimates, the skill's internals (when
/// `out` is given), the command sent, the stage times, and the monitor's
/// verdict when `monitor` is given.
TelemetryRow telemetryRow(const TickState& st, const control::SkillOutput* out, const Twist2& sent,
                          const robot_io::MonitorResult* monitor = nullptr);

}  // namespace cp::pipeline
