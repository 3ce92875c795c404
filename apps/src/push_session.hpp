#pragma once
// The operator's push, from first sight to stop: wait until robot and
// object are seen, plan from the object to the goal, build the corridor,
// run the skill tick by tick through the safety layer to the driver, record
// everything, and leave the robot stopped whatever happens.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "core/occupancy_grid.hpp"
#include "planning/planner.hpp"
#include "robot_io/safety_layer.hpp"
#include "tick_state.hpp"

namespace cp::app {

struct SessionParams {
  Vec2 goal = Vec2::Zero();
  double robot_radius = 0.23;
  std::optional<double> object_radius;  ///< nullopt: take the perceived estimate
  double wait_timeout = 10.0;           ///< s to see robot and object before giving up
  double stale_timeout = 0.3;           ///< s: older state stops the robot (safety)
  double time_limit = 300.0;            ///< s of push before the session fails
  double goal_tolerance = 0.1;          ///< m, the judge's (summary.json "delivered")
  std::string width_mode = "fixed";     ///< fixed | per_waypoint
  double max_width = 0.0;               ///< cap on the corridor width (0 = none)
  bool record_video = true;
  /// true: a live loop (video encoding may drop frames, never delay a tick);
  /// false: lockstep simulation (the overlay video keeps every frame).
  bool realtime = true;
};

struct SessionResult {
  bool delivered = false;
  bool corridor_violated = false;
  bool stopped_by_operator = false;
  bool runtime_fault = false;
  std::string end_state;  ///< done | failed | stopped
  std::string reason;
  double time_s = 0.0, robot_path_m = 0.0, object_path_m = 0.0, final_error_m = 0.0;
  double corridor_width_m = 0.0;
};

/// Draws the live overlay on a frame (corridor, target, discs, vectors, state).
using OverlayFn = std::function<void(cv::Mat& frame, const Corridor* corridor, const TickState& state,
                                     const control::SkillOutput* out)>;

class PushSession {
 public:
  PushSession(const SessionParams& params, const OccupancyGrid& map, planning::Planner& planner,
              control::PushController& controller, robot_io::SafetyLayer& safety, std::filesystem::path out_dir);

  void setOverlay(OverlayFn fn) { overlay_ = std::move(fn); }
  /// Polled every tick; true stops the robot at once (Ctrl-C, q/ESC in the window).
  void setStopRequest(std::function<bool()> fn) { stop_request_ = std::move(fn); }
  /// Polled every tick; a message means a runtime fault (robot unreachable):
  /// the robot is stopped and the session ends with exit code 3.
  void setFaultCheck(std::function<std::optional<std::string>()> fn) { fault_check_ = std::move(fn); }
  /// End of input is the normal end (replay), not a fault.
  void setInputEndIsNormal(bool v) { input_end_normal_ = v; }
  /// Shows the overlay frame (live window); returns false to stop.
  void setViewer(std::function<bool(const cv::Mat&)> fn) { viewer_ = std::move(fn); }

  /// Runs the whole push and writes telemetry.csv, summary.json,
  /// trajectory.png, signals.png and overlay.mp4 into the output directory.
  SessionResult run(StateSource& source);

 private:
  SessionParams params_;
  const OccupancyGrid& map_;
  planning::Planner& planner_;
  control::PushController& controller_;
  robot_io::SafetyLayer& safety_;
  std::filesystem::path out_;
  OverlayFn overlay_;
  std::function<bool()> stop_request_;
  std::function<bool(const cv::Mat&)> viewer_;
  std::function<std::optional<std::string>()> fault_check_;
  bool input_end_normal_ = false;
};

/// Writes summary.json (INTERFACES.md).
void writeSummaryJson(const SessionResult& r, const std::filesystem::path& file);

}  // namespace cp::app
