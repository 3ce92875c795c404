#include "control/start_room.hpp"

#include <algorithm>
#include <cmath>

namespace cp::control {

double StartRoom::update(double excess) {
  if (!std::isfinite(excess)) return room_;
  if (!started_) {
    started_ = true;
    room_ = std::max(0.0, excess);
  }
  if (excess <= 0.0) room_ = 0.0;  // inside once: from now on the edge is the limit
  return room_;
}

}  // namespace cp::control
