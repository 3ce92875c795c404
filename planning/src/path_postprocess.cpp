#include "planning/path_postprocess.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace cp::planning {

cp::Path resamplePath(const std::vector<cp::Vec2>& points, double spacing) {
  if (!(spacing > 0.0)) throw InputError("resample_spacing must be > 0");
  return cp::Path(points).resampled(spacing);
}

std::vector<cp::Vec2> tightenPath(const ClearanceField& field, const std::vector<cp::Vec2>& points,
                                  double min_clearance, double spacing, int passes) {
  std::vector<cp::Vec2> path = points;
  for (int pass = 0; pass < passes && path.size() > 2; ++pass) {
    std::vector<cp::Vec2> dense{path.front()};
    for (std::size_t i = 1; i < path.size(); ++i) {
      const double length = (path[i] - path[i - 1]).norm();
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / spacing)));
      for (int k = 1; k <= pieces; ++k) dense.push_back(path[i - 1] + (path[i] - path[i - 1]) * (double(k) / pieces));
    }
    path = smoothLineOfSight(field, dense, min_clearance);
  }
  return path;
}

std::vector<double> clearanceProfile(const ClearanceField& field, const cp::Path& path) {
  std::vector<double> out;
  out.reserve(path.size());
  for (const cp::Vec2& p : path.points()) out.push_back(field.clearance(p));
  return out;
}

std::vector<cp::Vec2> escapeAlongGradient(const ClearanceField& field, const cp::Vec2& from,
                                          double min_clearance, double max_distance, bool& ok) {
  std::vector<cp::Vec2> out;
  ok = true;
  if (field.clearance(from) >= min_clearance) return out;
  const double step = 0.25 * field.grid().resolution;
  cp::Vec2 p = from;
  for (double travelled = 0.0; travelled < max_distance; travelled += step) {
    const cp::Vec2 g = field.gradient(p);
    if (g.norm() < 1e-9) break;
    p += step * g.normalized();
    out.push_back(p);
    if (field.clearance(p) >= min_clearance) return out;
  }
  ok = false;
  out.clear();
  return out;
}

}  // namespace cp::planning
