#pragma once
// How long movers have kept the push stopped, and when the push should
// replan around them: the session asks once per tick with the collision
// monitor's verdict. A person who steps aside within `stuck_timeout` costs
// only the wait; one who stays that long makes the push look for another
// way (and, where there is none, look again every `stuck_timeout`).
#include "robot_io/collision_monitor.hpp"

namespace cp::pipeline {

class MoverWait {
 public:
  explicit MoverWait(double stuck_timeout) : stuck_timeout_(stuck_timeout) {}

  /// The tick at `t` with the monitor's verdict `r`. True when the push has
  /// now been stopped by the monitor for stuck_timeout without a break
  /// (counted from the first stopped tick, or from the last time this
  /// returned true).
  bool update(double t, const robot_io::MonitorResult& r);
  /// The push resumed on a new corridor: the stop counts from now.
  void restart(double t) { since_ = t; }

  bool stopped() const { return stopped_; }
  /// s the monitor has held the push stopped so far (every stopped tick's
  /// period, summed).
  double timeStopped() const { return total_; }

 private:
  double stuck_timeout_;
  bool stopped_ = false;
  double since_ = 0.0;    ///< start of the current stop (or of its last replan)
  double last_t_ = 0.0;
  bool has_last_ = false;
  double total_ = 0.0;
};

}  // namespace cp::pipeline
