#include "trace_columns.hpp"

#include <cmath>

#include "control/motion_law.hpp"

namespace cp::plots::detail {

std::vector<double> relativeTimes(std::span<const TelemetryRow> trace) {
  double t0 = kNaN;
  for (const TelemetryRow& r : trace)
    if (std::isfinite(r.t)) {
      t0 = r.t;
      break;
    }
  std::vector<double> t;
  t.reserve(trace.size());
  for (const TelemetryRow& r : trace) t.push_back(r.t - t0);
  return t;
}

Range timeSpan(std::span<const double> t) {
  RangeBuilder b;
  b.add(t);
  return b.padded(0.0, {0.0, 1.0});
}

std::vector<double> column(std::span<const TelemetryRow> trace, double TelemetryRow::*field) {
  std::vector<double> v;
  v.reserve(trace.size());
  for (const TelemetryRow& r : trace) v.push_back(r.*field);
  return v;
}

std::vector<double> commandedSpeeds(std::span<const TelemetryRow> trace) {
  std::vector<double> v;
  v.reserve(trace.size());
  for (const TelemetryRow& r : trace) v.push_back(std::hypot(r.cmd_vx, r.cmd_vy));
  return v;
}

std::vector<double> modulatedSpeeds(std::span<const TelemetryRow> trace, double v_max) {
  std::vector<double> v;
  v.reserve(trace.size());
  for (const TelemetryRow& r : trace)
    v.push_back(std::isfinite(r.mu_gamma) ? control::modulatedSpeed(v_max, r.mu_gamma) : kNaN);
  return v;
}

}  // namespace cp::plots::detail
