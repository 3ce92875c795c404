#include "perception/object_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace cp::perception {

ObjectTracker::ObjectTracker(const ObjectTrackerParams& params) : p_(params) {}

void ObjectTracker::reset() {
  initialised_ = false;
  history_.clear();
  t_ = -1;
  rejections_ = 0;
}

void ObjectTracker::predict(Eigen::Vector4d& x, Eigen::Matrix4d& P, double dt) const {
  if (dt <= 0) return;
  // Beyond the extrapolation horizon the position stops following the velocity.
  const double move = std::min(dt, p_.max_extrapolation);
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = move;
  const double q = p_.accel_sigma * p_.accel_sigma;
  // Discrete white-acceleration noise over the whole gap.
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = Q(1, 1) = q * dt4 / 4;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * dt3 / 2;
  Q(2, 2) = Q(3, 3) = q * dt2;
  x = F * x;
  P = F * P * F.transpose() + Q;
}

void ObjectTracker::correct(Eigen::Vector4d& x, Eigen::Matrix4d& P, const cp::Vec2& z, double r2) const {
  const Eigen::Vector2d nu = z - x.head<2>();
  const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
  x = x + K * nu;
  P = P - K * P.topRows<2>();
  P = 0.5 * (P + P.transpose());
}

double ObjectTracker::gateDistance(const Eigen::Vector4d& x, const Eigen::Matrix4d& P, const cp::Vec2& z,
                                   double r2) const {
  const Eigen::Vector2d nu = z - x.head<2>();
  const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
  return nu.dot(S.ldlt().solve(nu));
}

void ObjectTracker::prune() {
  while (history_.size() > 1 && history_.front().t < t_ - p_.history_seconds) history_.pop_front();
}

FixResult ObjectTracker::addFix(double stamp, const cp::Vec2& z, double sigma) {
  if (!std::isfinite(stamp) || !isFinite(z)) return FixResult::RejectedInvalid;
  const double s = sigma > 0.0 ? sigma : p_.fix_sigma;
  const double r2 = s * s;
  const auto start = [&](FixResult why) {
    x_ << z.x(), z.y(), 0, 0;
    P_ = Eigen::Matrix4d::Zero();
    P_(0, 0) = P_(1, 1) = r2;
    P_(2, 2) = P_(3, 3) = p_.initial_velocity_sigma * p_.initial_velocity_sigma;
    t_ = stamp;
    initialised_ = true;
    rejections_ = 0;
    history_.assign(1, Step{stamp, z, r2, x_, P_});
    return why;
  };
  if (!initialised_) return start(FixResult::Initialised);
  if (stamp < t_) return addLateFix(stamp, z, r2);
  Eigen::Vector4d x = x_;
  Eigen::Matrix4d P = P_;
  predict(x, P, stamp - t_);
  if (gateDistance(x, P, z, r2) > p_.gate_chi2) {
    if (++rejections_ <= p_.max_consecutive_rejections) return FixResult::RejectedOutlier;
    return start(FixResult::Reinitialised);
  }
  correct(x, P, z, r2);
  x_ = x;
  P_ = P;
  t_ = stamp;
  rejections_ = 0;
  history_.push_back(Step{stamp, z, r2, x_, P_});
  prune();
  return FixResult::Accepted;
}

FixResult ObjectTracker::addLateFix(double stamp, const cp::Vec2& z, double r2) {
  // The state just before the late fix: the last kept step at or before it.
  if (history_.empty() || stamp < history_.front().t) return FixResult::RejectedTooOld;
  std::size_t i = history_.size() - 1;
  while (history_[i].t > stamp) --i;
  Eigen::Vector4d x = history_[i].x;
  Eigen::Matrix4d P = history_[i].P;
  predict(x, P, stamp - history_[i].t);
  // Gated where it belongs in time; a late outlier never restarts the
  // tracker (the newer fixes already say where the object is).
  if (gateDistance(x, P, z, r2) > p_.gate_chi2) return FixResult::RejectedOutlier;
  correct(x, P, z, r2);
  std::deque<Step> replay(history_.begin() + static_cast<std::ptrdiff_t>(i) + 1, history_.end());
  history_.resize(i + 1);
  history_.push_back(Step{stamp, z, r2, x, P});
  // The later fixes again, on top (each was accepted: no gate).
  for (const Step& later : replay) {
    predict(x, P, later.t - history_.back().t);
    correct(x, P, later.z, later.r2);
    history_.push_back(Step{later.t, later.z, later.r2, x, P});
  }
  x_ = x;
  P_ = P;
  return FixResult::Accepted;
}

ObjectEstimate ObjectTracker::estimate(double now) const {
  ObjectEstimate e;
  if (!initialised_) return e;
  Eigen::Vector4d x = x_;
  Eigen::Matrix4d P = P_;
  predict(x, P, now - t_);
  e.valid = true;
  e.position = x.head<2>();
  // Past the extrapolation horizon the object is taken to be at rest.
  e.velocity = now - t_ <= p_.max_extrapolation ? cp::Vec2(x.tail<2>()) : cp::Vec2::Zero();
  e.position_covariance = P.topLeftCorner<2, 2>();
  e.age = now - t_;
  return e;
}

}  // namespace cp::perception
