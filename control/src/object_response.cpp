#include "control/object_response.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

void ObjectResponse::reset(const ObjectResponseConfig& c) {
  c_ = c;
  forget_ = c.memory > 1.0 ? 1.0 - 1.0 / c.memory : 0.0;
  s11_ = s12_ = s22_ = b1_ = b2_ = n_ = 0.0;
}

void ObjectResponse::observe(const Vec2& push_dir, const Vec2& motion_dir) {
  const double nu = push_dir.norm(), nd = motion_dir.norm();
  if (!(nu > 1e-12 && nd > 1e-12) || !std::isfinite(nu) || !std::isfinite(nd)) return;
  const Vec2 u = push_dir / nu, d = motion_dir / nd;
  const Vec2 dp(-d.y(), d.x());
  const double y = -dp.dot(u);
  const double x1 = dp.x() * u.x() - dp.y() * u.y(), x2 = dp.x() * u.y() + dp.y() * u.x();
  s11_ = forget_ * s11_ + x1 * x1;
  s12_ = forget_ * s12_ + x1 * x2;
  s22_ = forget_ * s22_ + x2 * x2;
  b1_ = forget_ * b1_ + x1 * y;
  b2_ = forget_ * b2_ + x2 * y;
  n_ = forget_ * n_ + 1.0;
}

Vec2 ObjectResponse::pq() const {
  const double a = s11_ + c_.prior_weight, b = s12_, d = s22_ + c_.prior_weight;
  const double det = a * d - b * b;
  if (!(det > 1e-12)) return Vec2::Zero();
  Vec2 v((d * b1_ - b * b2_) / det, (a * b2_ - b * b1_) / det);
  const double k = v.norm();
  if (k > c_.max_anisotropy) v *= c_.max_anisotropy / k;
  return v;
}

double ObjectResponse::anisotropy() const { return pq().norm(); }

double ObjectResponse::ratio() const {
  const double k = anisotropy();
  return (1.0 - k) / (1.0 + k);
}

double ObjectResponse::axisAngle() const {
  const Vec2 v = pq();
  if (!(v.norm() > 0.0)) return 0.0;
  double a = 0.5 * std::atan2(v.y(), v.x());  // (-pi/2, pi/2]
  if (a <= -0.5 * kPi) a += kPi;
  return a;
}

Vec2 ObjectResponse::predictedMotion(const Vec2& push_dir) const {
  const Vec2 v = pq();
  const Vec2 m((1.0 + v.x()) * push_dir.x() + v.y() * push_dir.y(), v.y() * push_dir.x() + (1.0 - v.x()) * push_dir.y());
  const double n = m.norm();
  return n > 1e-12 ? Vec2(m / n) : Vec2(Vec2::Zero());
}

Vec2 ObjectResponse::inversePush(const Vec2& wanted) const {
  const Vec2 v = pq();
  // M^-1 = [[1 - p, -q], [-q, 1 + p]] / (1 - k^2); the positive factor drops out.
  const Vec2 u((1.0 - v.x()) * wanted.x() - v.y() * wanted.y(), -v.y() * wanted.x() + (1.0 + v.x()) * wanted.y());
  const double n = u.norm();
  return n > 1e-12 ? Vec2(u / n) : Vec2(Vec2::Zero());
}

void RotationResponse::reset(double memory, double prior_slope, double prior_weight) {
  forget_ = memory > 1.0 ? 1.0 - 1.0 / memory : 0.0;
  prior_slope_ = prior_slope;
  prior_w_ = std::max(prior_weight, 1e-3);
  s11_ = s12_ = s22_ = b1_ = b2_ = 0.0;
}

void RotationResponse::observe(double beta, double omega) {
  if (!std::isfinite(beta) || !std::isfinite(omega)) return;
  s11_ = forget_ * s11_ + 1.0;
  s12_ = forget_ * s12_ + beta;
  s22_ = forget_ * s22_ + beta * beta;
  b1_ = forget_ * b1_ + omega;
  b2_ = forget_ * b2_ + beta * omega;
}

Vec2 RotationResponse::solve() const {
  // The prior: bias 0 and slope prior_slope, each worth prior_w_ steps (the
  // slope's in units of a push 1 rad off the motion).
  const double a = s11_ + prior_w_, b = s12_, d = s22_ + prior_w_;
  const double r1 = b1_, r2 = b2_ + prior_w_ * prior_slope_;
  const double det = a * d - b * b;
  if (!(det > 1e-12)) return {0.0, prior_slope_};
  return {(d * r1 - b * r2) / det, (a * r2 - b * r1) / det};
}

double RotationResponse::bias() const { return solve().x(); }
double RotationResponse::slope() const { return solve().y(); }

double RotationResponse::pushFor(double omega, double max_beta) const {
  const Vec2 c = solve();
  constexpr double kMinSlope = 0.2;  // 1/m per rad: below, the push's angle does not turn it measurably
  if (!(std::abs(c.y()) >= kMinSlope)) return 0.0;
  return std::clamp((omega - c.x()) / c.y(), -max_beta, max_beta);
}

double axisMisalignment(double axis_angle, double heading) {
  double d = std::remainder(axis_angle - heading, kPi);  // [-pi/2, pi/2]
  if (d <= -0.5 * kPi) d += kPi;
  return d;
}

double responseOffset(const ObjectResponse& model, const Vec2& wanted, double max_offset) {
  const Vec2 u = model.inversePush(wanted);
  if (!(u.norm() > 0.0) || !(max_offset > 0.0)) return 0.0;
  const double off = angleDiff(std::atan2(u.y(), u.x()), std::atan2(wanted.y(), wanted.x()));
  return std::clamp(off, -max_offset, max_offset);
}

void RollingAxis::reset(const RollingAxisConfig& c) {
  c_ = c;
  n_ = 0.0;
  doubled_ = Vec2::Zero();
  slip_sum_ = 0.0;
}

void RollingAxis::observe(const Vec2& push, const Vec2& motion) {
  const double np = push.norm(), nm = motion.norm();
  if (!(np > 1e-12) || !(nm > 1e-12) || !std::isfinite(np) || !std::isfinite(nm)) return;
  const double a = std::atan2(motion.y(), motion.x());
  // The motion's angle off the push's line (an axis: a rail pushed either
  // way along its axis goes with the push).
  const double off = std::abs(angleDiff(a, std::atan2(push.y(), push.x())));
  const double slip = std::min(off, kPi - off);
  const double keep = c_.memory > 1.0 ? 1.0 - 1.0 / c_.memory : 0.0;
  n_ = keep * n_ + 1.0;
  doubled_ = keep * doubled_ + Vec2(std::cos(2.0 * a), std::sin(2.0 * a));
  slip_sum_ = keep * slip_sum_ + slip;
}

double RollingAxis::axis() const {
  if (!(doubled_.norm() > 1e-12)) return 0.0;
  return wrapAngle(0.5 * std::atan2(doubled_.y(), doubled_.x()));
}

double RollingAxis::consistency() const { return n_ > 1e-12 ? std::min(1.0, doubled_.norm() / n_) : 0.0; }

double RollingAxis::slip() const { return n_ > 1e-12 ? slip_sum_ / n_ : 0.0; }

bool RollingAxis::rolls() const {
  return n_ >= c_.min_evidence && consistency() >= c_.min_consistency && slip() >= c_.min_slip;
}

}  // namespace cp::control
