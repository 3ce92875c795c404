#include "pipeline/mover_wait.hpp"

namespace cp::pipeline {

bool MoverWait::update(double t, const robot_io::MonitorResult& r) {
  const bool stop = r.verdict == robot_io::MonitorVerdict::Stop;
  // The period before this tick counts as stopped when the last tick stopped.
  if (has_last_ && stopped_ && t > last_t_) total_ += t - last_t_;
  has_last_ = true;
  last_t_ = t;
  if (stop && !stopped_) since_ = t;
  stopped_ = stop;
  if (!stop || t - since_ < stuck_timeout_) return false;
  since_ = t;
  return true;
}

}  // namespace cp::pipeline
