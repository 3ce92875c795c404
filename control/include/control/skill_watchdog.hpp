#pragma once
// The checks every pushing skill makes on each tick before it computes a
// command: the push's overall timeout, the object's absence, delivery, and
// progress along the path. One watchdog for every controller, so each stops
// and fails for the same reasons at the same times.
#include <limits>
#include <string>

#include "control/params.hpp"
#include "control/push_controller.hpp"

namespace cp::control {

/// What the tick must do after the watchdog's look.
struct WatchVerdict {
  enum class Kind { Go, Hold, Fail, Done } kind = Kind::Go;
  std::string reason;  ///< for Hold (zero command this tick), Fail and Done
  bool go() const { return kind == Kind::Go; }
};

/// [ours] m: nearer the goal than this, the object came closer (done_stall_time).
constexpr double kDoneStallProgress = 0.01;

/// [ours] The object lies within `tolerance` of the goal and has not come
/// kDoneStallProgress closer than `best` (its least distance since it last
/// did, updated here) within `stall_time` s since `t_best` (updated here).
/// At the corridor's round end a robot that cannot fit beside the object
/// pushes it the last few centimetres only by relocating round it, past the
/// edge: stopping inside the tolerance instead delivers it inside the
/// corridor. stall_time <= 0: never. Pure but for its two state arguments.
bool nearGoalStalled(double t, double d_goal, double tolerance, double stall_time, double& best, double& t_best);

class SkillWatchdog {
 public:
  void reset();
  /// The start of a tick: time finite, the push within its timeout, the
  /// object seen (Hold while it is missing, Fail once missing longer than
  /// object_lost_timeout) and not yet delivered (within goal_tolerance -
  /// done_margin of the goal). The first call starts the clock. The time
  /// since the last call is not counted against no_progress_window while
  /// `in.held` (the robot held still from outside). [ours] done_stall_time:
  /// also delivered once the object has lain within goal_tolerance of the
  /// goal that long without coming kDoneStallProgress closer (nearGoalStalled).
  WatchVerdict admit(const SkillInput& in, const Vec2& goal, const SkillParams& p);
  /// Progress: `remaining` (m, the object's way left) must drop by
  /// no_progress_min within every no_progress_window.
  WatchVerdict progress(double t, double remaining, const SkillParams& p);

 private:
  bool started_ = false;
  double t_start_ = 0.0, t_last_seen_ = 0.0, t_progress_ = 0.0, t_last_ = 0.0;
  double best_remaining_ = std::numeric_limits<double>::infinity();
  double best_goal_ = std::numeric_limits<double>::infinity();  // [ours] m, done_stall_time's least distance
  double t_best_goal_ = 0.0;                                     // [ours] s, when it was reached
};

}  // namespace cp::control
