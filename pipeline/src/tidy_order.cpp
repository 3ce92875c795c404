#include "pipeline/tidy_order.hpp"

#include <limits>

namespace cp::pipeline {

int nextToDeliver(const Vec2& robot, const std::vector<TidyCandidate>& candidates) {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const TidyCandidate& c : candidates) {
    const double cost = (c.position - robot).norm() + (c.goal - c.position).norm();
    if (cost < best_cost || (cost == best_cost && c.index < best)) {
      best_cost = cost;
      best = c.index;
    }
  }
  return best;
}

}  // namespace cp::pipeline
