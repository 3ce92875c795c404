#pragma once
// The push from first sight to stop, the same for every mode (run, sim,
// demo, replay, eval, the latency benchmark): wait until robot and object
// are seen (holding the robot still), plan, build the corridor, tick
// (perception -> skill -> safety -> driver) until done, failed, stopped or
// out of time, stop the robot, let the judge take its last look, and tell
// every observer what happened. Where the state comes from is a
// StateSource; how the plan is made is a PlanFn; what is written is up to
// the observers.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/push_controller.hpp"
#include "pipeline/mover_replan.hpp"
#include "pipeline/push_judge.hpp"
#include "pipeline/push_tick.hpp"
#include "pipeline/session_observer.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

struct SessionParams {
  Vec2 goal = Vec2::Zero();
  double robot_radius = 0.23;
  std::optional<double> object_radius;  ///< nullopt: take the perceived estimate
  double wait_timeout = 10.0;           ///< s to see robot and object before giving up
  double stale_timeout = 0.3;           ///< s: an older object fix is "not visible" to the skill
  double time_limit = 300.0;            ///< s of push before the session fails
  double goal_tolerance = 0.1;          ///< m, the judge's (summary.json "delivered")
  /// s the simulated world runs with the robot stopped before the judge
  /// measures the final error (0: measure at once).
  double settle_time = 2.0;
  /// Log every state change (the operator's log); off for batch trials.
  bool log_states = true;
  /// The collision monitor's zones and the reaction to movers (scene.yaml
  /// collision_monitor:); stuck_timeout is when the push replans around a
  /// mover (setReplan) or, without another way, waits and says so.
  robot_io::CollisionMonitorParams monitor;
};

/// Plans from the object's first position to the goal: path and corridor.
using PlanFn = std::function<PlanInfo(const Vec2& object, const Vec2& goal, double object_radius)>;

/// How the operator (or a test) steers a running session. Every member is
/// optional and polled once per tick on the control thread.
struct SessionControl {
  std::function<bool()> stop_requested;                  ///< Ctrl-C, q/ESC, the console's Stop
  std::function<std::optional<std::string>()> fault;     ///< a runtime fault (robot unreachable)
  std::function<bool()> holding;                         ///< true: wait before planning (console --hold)
  std::function<std::optional<Vec2>()> goal;             ///< the operator's goal, when set
};

/// Draws the live overlay onto a copy of the tick's frame.
using OverlayFn = std::function<void(cv::Mat& frame, const Corridor* corridor, const TickState& state,
                                     const control::SkillOutput* out)>;

class PushSession {
 public:
  PushSession(const SessionParams& params, PlanFn plan, control::PushController& controller,
              robot_io::SafetyLayer& safety);

  void addObserver(SessionObserver* observer) { observers_.push_back(observer); }
  void setControl(SessionControl control) { control_ = std::move(control); }
  void setOverlay(OverlayFn fn) { overlay_ = std::move(fn); }
  /// How to plan around movers that keep the push stopped; without it the
  /// robot waits for them.
  void setReplan(ReplanFn fn) { replan_ = std::move(fn); }
  /// The static obstacles the skill's command slides along within `band`
  /// (PushTick::setStaticRoom); without it the command is the skill's.
  void setStaticRoom(std::shared_ptr<const planning::ClearanceField> field, double band) {
    room_ = std::move(field);
    tick_.setStaticRoom(room_.get(), band);
  }

  /// Runs the whole push; the robot is stopped when it returns or throws.
  SessionResult run(StateSource& source);

 private:
  void notifyTick(const TickState& st, const control::SkillOutput* out, const Twist2& sent,
                  const Corridor* corridor, TelemetryRow& row, const robot_io::MonitorResult* monitor = nullptr);
  bool stopRequested() const { return control_.stop_requested && control_.stop_requested(); }
  std::optional<std::string> fault() const { return control_.fault ? control_.fault() : std::nullopt; }

  SessionParams params_;
  PlanFn plan_;
  control::PushController& controller_;
  robot_io::SafetyLayer& safety_;
  PushTick tick_;
  SessionControl control_;
  OverlayFn overlay_;
  ReplanFn replan_;
  std::shared_ptr<const planning::ClearanceField> room_;
  std::vector<SessionObserver*> observers_;
  std::vector<StageTimes> times_;
};

/// Median and 99th percentile of each stage over the ticks (NaN-free stages only).
void summariseTimes(const std::vector<StageTimes>& times, StageTimes& median, StageTimes& p99);

}  // namespace cp::pipeline
