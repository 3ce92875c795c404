#include "control/rail_drive.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

double pursuitTurn(double heading, const Vec2& to_point) {
  const double d = to_point.norm();
  if (!(d > 1e-9) || !std::isfinite(d)) return 0.0;
  const double eta = angleDiff(std::atan2(to_point.y(), to_point.x()), heading);
  return 2.0 * std::sin(eta) / d;
}

void TurnPerShift::reset(const TurnPerShiftConfig& c) {
  c_ = c;
  n_ = 0.0;
  s1_ = sx_ = sxx_ = sy_ = sxy_ = 0.0;
  solve();
}

void TurnPerShift::observe(double shift, double turn_per_metre) {
  if (!std::isfinite(shift) || !std::isfinite(turn_per_metre)) return;
  const double x = shift / c_.scale;
  const double keep = c_.memory > 1.0 ? 1.0 - 1.0 / c_.memory : 0.0;
  n_ = keep * n_ + 1.0;
  s1_ = keep * s1_ + 1.0;
  sx_ = keep * sx_ + x;
  sxx_ = keep * sxx_ + x * x;
  sy_ = keep * sy_ + turn_per_metre;
  sxy_ = keep * sxy_ + x * turn_per_metre;
  solve();
}

void TurnPerShift::solve() {
  // The prior: prior_weight steps with bias 0 on the intercept and
  // prior_weight steps of slope prior_slope at x = 1 (a ridge on each term).
  const double w = c_.prior_weight;
  const double b0 = c_.prior_slope * c_.scale;  // the slope per unit x
  const double a11 = s1_ + w, a12 = sx_, a22 = sxx_ + w;
  const double r1 = sy_, r2 = sxy_ + w * b0;
  const double det = a11 * a22 - a12 * a12;
  if (!(std::abs(det) > 1e-12)) {
    bias_ = 0.0;
    slope_ = c_.prior_slope;
    return;
  }
  bias_ = (a22 * r1 - a12 * r2) / det;
  slope_ = (a11 * r2 - a12 * r1) / det / c_.scale;
}

double TurnPerShift::shiftFor(double turn, double max_shift) const {
  // A slope near zero would ask for the largest shift either way on noise:
  // its magnitude is taken at least a fifth of the prior's.
  const double min_slope = 0.2 * std::abs(c_.prior_slope);
  double slope = slope_;
  if (std::abs(slope) < min_slope) slope = slope < 0.0 ? -min_slope : min_slope;
  if (!(min_slope > 0.0) && !(std::abs(slope) > 1e-12)) return 0.0;
  const double e = (turn - bias_) / slope;
  return std::isfinite(e) ? std::clamp(e, -max_shift, max_shift) : 0.0;
}

}  // namespace cp::control
