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

class SkillWatchdog {
 public:
  void reset();
  /// The start of a tick: time finite, the push within its timeout, the
  /// object seen (Hold while it is missing, Fail once missing longer than
  /// object_lost_timeout) and not yet delivered (within goal_tolerance -
  /// done_margin of the goal). The first call starts the clock. The time
  /// since the last call is not counted against no_progress_window while
  /// `in.held` (the robot held still from outside).
  WatchVerdict admit(const SkillInput& in, const Vec2& goal, const SkillParams& p);
  /// Progress: `remaining` (m, the object's way left) must drop by
  /// no_progress_min within every no_progress_window.
  WatchVerdict progress(double t, double remaining, const SkillParams& p);

 private:
  bool started_ = false;
  double t_start_ = 0.0, t_last_seen_ = 0.0, t_progress_ = 0.0, t_last_ = 0.0;
  double best_remaining_ = std::numeric_limits<double>::infinity();
};

}  // namespace cp::control
