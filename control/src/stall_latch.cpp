#include "control/stall_latch.hpp"

namespace cp::control {

void StallLatch::reset() {
  closed_ = false;
  started_ = false;
  best_ = 0.0;
  t_best_ = 0.0;
}

bool StallLatch::update(double t, double remaining) {
  if (!started_) {
    started_ = true;
    best_ = remaining;
    t_best_ = t;
    return closed_;
  }
  // Closed, only `release` of progress opens it (a few centimetres gained
  // with the room would otherwise take it away again at once).
  if (remaining < best_ - (closed_ ? release_ : progress_min_)) {
    closed_ = false;
    best_ = remaining;
    t_best_ = t;
    return closed_;
  }
  if (!closed_ && after_ > 0.0 && t - t_best_ > after_) {
    closed_ = true;
    best_ = remaining;
    t_best_ = t;
  }
  return closed_;
}

}  // namespace cp::control
