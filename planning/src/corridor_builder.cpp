#include "planning/corridor_builder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace cp::planning {

WidthMode parseWidthMode(const std::string& text, const std::string& where) {
  if (text == "fixed") return WidthMode::Fixed;
  if (text == "per_waypoint") return WidthMode::PerWaypoint;
  throw InputError(where + ": must be fixed or per_waypoint (got '" + text + "')");
}

cp::Corridor buildCorridor(const PlanResult& plan, double robot_radius, double object_radius,
                           const CorridorOptions& options) {
  if (plan.path.empty()) throw InputError("corridor: the plan has no path");
  if (plan.clearance.size() != plan.path.size())
    throw InputError("corridor: " + std::to_string(plan.clearance.size()) + " clearances for " +
                     std::to_string(plan.path.size()) + " waypoints");
  if (!(robot_radius > 0.0) || !std::isfinite(robot_radius))
    throw InputError("corridor: robot radius must be > 0 (got " + std::to_string(robot_radius) + ")");
  if (!(object_radius > 0.0) || !std::isfinite(object_radius))
    throw InputError("corridor: object radius must be > 0 (got " + std::to_string(object_radius) + ")");
  if (!(options.max_width >= 0.0) || !std::isfinite(options.max_width))
    throw InputError("corridor: max_width must be >= 0 (got " + std::to_string(options.max_width) + ")");

  std::vector<double> widths(plan.clearance.size());
  for (std::size_t i = 0; i < widths.size(); ++i) {
    double w = 2.0 * plan.clearance[i];
    if (options.max_width > 0.0) w = std::min(w, options.max_width);
    widths[i] = w;
  }
  const auto narrowest = std::min_element(widths.begin(), widths.end());
  const double w_min = *narrowest;
  if (!(w_min > 2.0 * object_radius)) {
    const cp::Vec2 at = plan.path[static_cast<std::size_t>(narrowest - widths.begin())];
    throw InputError("corridor: width " + std::to_string(w_min) + " m at (" + std::to_string(at.x()) + ", " +
                     std::to_string(at.y()) + ") cannot hold the object (diameter " +
                     std::to_string(2.0 * object_radius) + " m)");
  }
  const double robot_beside = 4.0 * (robot_radius + object_radius);
  if (w_min < robot_beside)
    spdlog::warn("corridor: width {:.3f} m is below 4 (r_R + r_O) = {:.3f} m: the robot cannot pass beside the "
                 "object (zeta = {:.3f})",
                 w_min, robot_beside, inflexibility(w_min, robot_radius, object_radius));
  if (options.mode == WidthMode::Fixed) return cp::Corridor(plan.path, w_min, robot_radius, object_radius);
  return cp::Corridor(plan.path, std::move(widths), robot_radius, object_radius);
}

}  // namespace cp::planning
