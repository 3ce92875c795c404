#pragma once
// What a push tells the world while it runs. The session calls its
// observers in order on the control thread; an observer that does real work
// (encoding video, serving a web page) hands it to its own thread, so that
// no observer ever delays a tick. The recorder, the overlay video, the
// outputs (telemetry.csv, summary.json, figures) and the web console are
// observers; so is a test that wants to see every tick.
#include <opencv2/core.hpp>

#include <limits>
#include <optional>
#include <string>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "core/occupancy_grid.hpp"
#include "core/telemetry.hpp"
#include "pipeline/tick_state.hpp"
#include "planning/planner.hpp"
#include "robot_io/collision_monitor.hpp"

namespace cp::pipeline {

/// The plan the push follows, known once robot and object were seen.
struct PlanInfo {
  const OccupancyGrid* map = nullptr;         ///< null for a protocol corridor (eval)
  std::optional<planning::PlanResult> plan;   ///< null for a protocol corridor
  Corridor corridor;
  Vec2 goal = Vec2::Zero();
  double robot_radius = 0.0;
  double object_radius = 0.0;
};

/// One tick as it happened.
struct TickRecord {
  const TickState& state;
  /// The skill's output; null while the session waits for robot and object.
  const control::SkillOutput* out = nullptr;
  Twist2 sent;             ///< what the driver got (after the safety layer)
  TelemetryRow row;        ///< the telemetry.csv row of this tick
  /// The collision monitor's look at this tick; null while the session
  /// waits (no skill tick) or where no monitor runs.
  const robot_io::MonitorResult* monitor = nullptr;
};

struct SessionResult {
  bool delivered = false;
  bool corridor_violated = false;
  bool stopped_by_operator = false;
  bool runtime_fault = false;
  std::string end_state;  ///< done | failed | stopped
  std::string reason;
  /// True once the push began (robot and object seen, the hold released,
  /// the plan made); false for a session that ended while it waited.
  bool pushed = false;
  /// s the session waited (holding the robot still) before the push began,
  /// or until it ended when it never began.
  double waited_s = 0.0;
  /// time_s: s of push (0 when it never began). final_error_m: m from the
  /// object to the goal at the end; when the session ended while it waited,
  /// the distance of the object last seen, NaN when it was never seen.
  double time_s = 0.0, robot_path_m = 0.0, object_path_m = 0.0, final_error_m = 0.0;
  double max_violation_m = 0.0;
  double corridor_width_m = 0.0;
  /// Movers: s the collision monitor held the push stopped, the replans
  /// around them, and the smallest estimated gap from a mover to the robot
  /// or the object over the push (m, infinite without movers).
  double time_stopped_s = 0.0;
  int replans = 0;
  double min_mover_clearance_m = std::numeric_limits<double>::infinity();
  long ticks = 0;
  /// Median and 99th percentile of each stage over the push, ms.
  StageTimes timing_median, timing_p99;
  /// Frames and detections refused; nullopt without a camera (ground truth).
  std::optional<PerceptionCounts> perception;
};

class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  virtual void onPlan(const PlanInfo& plan) { (void)plan; }
  virtual void onTick(const TickRecord& tick) { (void)tick; }
  /// True for observers that use onFrame: the session copies the frame and
  /// draws the overlay only when one of them does (not every tick for the
  /// telemetry alone).
  virtual bool wantsFrames() const { return false; }
  /// The tick's camera frame with the overlay drawn (only ticks with a frame).
  virtual void onFrame(const cv::Mat& overlay, const TickRecord& tick) {
    (void)overlay;
    (void)tick;
  }
  virtual void onEnd(const SessionResult& result) { (void)result; }
};

}  // namespace cp::pipeline
