#include "pipeline/push_legs.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.hpp"

namespace cp::pipeline {

std::optional<std::size_t> firstLegEnd(const Path& path, const LegParams& p) {
  const double length = path.length();
  if (path.size() < 3 || length < p.min_leg + p.min_rest) return std::nullopt;
  auto heading = [&](double s) {
    const Vec2 d = path.pointAt(std::min(length, s + p.heading_span)) - path.pointAt(s);
    return std::atan2(d.y(), d.x());
  };
  const double first = heading(0.0);
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const double s = path.arcLength(k);
    if (s > length - p.min_rest) break;
    const double turned = std::fabs(wrapAngle(heading(s) - first));
    if (turned > p.turn) {
      // The turn begins a little before the heading measured ahead of it
      // shows it; the leg ends where it began, not short of it.
      // A turn at once: the first leg is min_leg long.
      const std::size_t end = path.indexAtOrAfter(std::max(p.min_leg, s + 0.5 * p.heading_span));
      return std::min(end, path.size() - 2);
    }
  }
  return std::nullopt;
}

planning::PlanResult planUpTo(const planning::PlanResult& plan, std::size_t end) {
  planning::PlanResult cut = plan;
  const std::vector<Vec2>& pts = plan.path.points();
  cut.path = Path(std::vector<Vec2>(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(end + 1)));
  if (plan.clearance.size() == pts.size()) {
    cut.clearance.assign(plan.clearance.begin(), plan.clearance.begin() + static_cast<std::ptrdiff_t>(end + 1));
    cut.min_clearance = *std::min_element(cut.clearance.begin(), cut.clearance.end());
  }
  return cut;
}

}  // namespace cp::pipeline
