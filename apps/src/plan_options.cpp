#include "plan_options.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace cp::app {
namespace {

/// Refuses a value outside [lo, hi] or NaN, naming the option. `lo_open`
/// excludes lo itself (a radius of 0 is not a radius).
void requireInRange(double v, double lo, double hi, const std::string& option, bool lo_open = false) {
  if ((lo_open ? v > lo : v >= lo) && v <= hi) return;
  std::ostringstream msg;
  msg << option << ": must lie in " << (lo_open ? "(" : "[") << lo << ", " << hi << "] (got " << v << ")";
  throw InputError(msg.str());
}

void requireFinite(const std::vector<double>& xy, const std::string& option) {
  for (double v : xy)
    if (!std::isfinite(v)) {
      std::ostringstream msg;
      msg << option << ": must be finite (got " << v << ")";
      throw InputError(msg.str());
    }
}

}  // namespace

/// The physical caps are generous (a Robotino is 0.23 m in radius) but
/// exclude typos and NaN.
void checkPlanOptions(const PlanOptions& o) {
  if (given(o.object_radius_opt)) requireInRange(o.object_radius, 0.0, 5.0, "--object-radius", true);
  if (given(o.robot_radius_opt)) requireInRange(o.robot_radius, 0.0, 2.0, "--robot-radius", true);
  if (given(o.time_limit_opt)) requireInRange(o.time_limit, 0.0, 600.0, "--time-limit", true);
  if (given(o.max_width_opt)) requireInRange(o.max_width, 0.0, 100.0, "--max-width");
  if (given(o.seed_opt) && o.seed < 0) throw InputError("--seed: must be >= 0 (got " + std::to_string(o.seed) + ")");
  requireFinite(o.start, "--start");
  requireFinite(o.goal, "--goal");
}

}  // namespace cp::app
