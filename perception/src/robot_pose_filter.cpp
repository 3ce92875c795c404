#include "perception/robot_pose_filter.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/angles.hpp"

namespace cp::perception {

const char* toString(FixResult r) {
  switch (r) {
    case FixResult::Accepted: return "accepted";
    case FixResult::Initialised: return "initialised";
    case FixResult::RejectedOutlier: return "rejected (outlier)";
    case FixResult::RejectedTooOld: return "rejected (older than the odometry history)";
    case FixResult::RejectedInvalid: return "rejected (not finite)";
    case FixResult::Reinitialised: return "reinitialised (too many rejections)";
  }
  return "?";
}

RobotPoseFilter::RobotPoseFilter(const RobotFilterParams& params) : p_(params) { reset(); }

void RobotPoseFilter::reset() {
  history_.clear();
  initialised_ = false;
  have_odometry_ = false;
  last_ = {-1, {}, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  last_fix_stamp_ = last_odom_stamp_ = first_fix_stamp_ = -1;
  rejections_ = 0;
}

void RobotPoseFilter::randomWalk(Eigen::Matrix3d& P, double dt) const {
  if (dt <= 0) return;
  P(0, 0) += p_.random_walk_position * p_.random_walk_position * dt;
  P(1, 1) += p_.random_walk_position * p_.random_walk_position * dt;
  P(2, 2) += p_.random_walk_yaw * p_.random_walk_yaw * dt;
}

// Applies the odometry increment from `from` to `to` (robot frame) to the state.
void RobotPoseFilter::propagate(const Node& from, Node& to) const {
  const cp::Vec2 d_local = from.odom.rotateToLocal(to.odom.position() - from.odom.position());
  const double d_yaw = angleDiff(to.odom.yaw, from.odom.yaw);
  const double yaw = from.x.z();
  const double c = std::cos(yaw), s = std::sin(yaw);
  to.x = from.x + Eigen::Vector3d(c * d_local.x() - s * d_local.y(), s * d_local.x() + c * d_local.y(), d_yaw);
  to.x.z() = wrapAngle(to.x.z());
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -s * d_local.x() - c * d_local.y();
  F(1, 2) = c * d_local.x() - s * d_local.y();
  const double dist = d_local.norm();
  const double sp = p_.odom_noise_per_metre * dist;
  const double sy = p_.odom_noise_per_radian * std::abs(d_yaw) + p_.odom_yaw_noise_per_metre * dist;
  const double dt = std::max(0.0, to.t - from.t);
  const double tp2 = p_.odom_noise_position_per_sqrt_s * p_.odom_noise_position_per_sqrt_s * dt;
  const double ty2 = p_.odom_noise_yaw_per_sqrt_s * p_.odom_noise_yaw_per_sqrt_s * dt;
  Eigen::Matrix3d Q = Eigen::Vector3d(sp * sp + tp2, sp * sp + tp2, sy * sy + ty2).asDiagonal();
  to.P = F * from.P * F.transpose() + Q;
}

void RobotPoseFilter::prune() {
  if (history_.empty()) return;
  const double oldest = history_.back().t - p_.history_seconds;
  while (history_.size() > 2 && history_[1].t < oldest) history_.pop_front();
}

void RobotPoseFilter::addOdometry(double stamp, const cp::Pose2& odom) {
  if (!std::isfinite(stamp) || !isFinite(odom)) return;
  if (have_odometry_ && stamp <= last_odom_stamp_) return;
  Node n{stamp, odom, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  if (!history_.empty()) {
    propagate(history_.back(), n);
  } else if (initialised_) {
    // First odometry after fixes without odometry: start from the fix state.
    n.x = last_.x;
    n.P = last_.P;
    randomWalk(n.P, stamp - last_.t);
  }
  history_.push_back(n);
  have_odometry_ = true;
  last_odom_stamp_ = stamp;
  prune();
}

FixResult RobotPoseFilter::addFix(double stamp, const cp::Pose2& z_pose, double position_sigma, double yaw_sigma) {
  if (!std::isfinite(stamp) || !isFinite(z_pose)) return FixResult::RejectedInvalid;
  const Eigen::Vector3d z(z_pose.x, z_pose.y, wrapAngle(z_pose.yaw));
  const double sp = position_sigma > 0.0 ? position_sigma : p_.fix_position_sigma;
  const double sy = yaw_sigma > 0.0 ? yaw_sigma : p_.fix_yaw_sigma;
  const Eigen::Matrix3d R = Eigen::Vector3d(sp * sp, sp * sp, sy * sy).asDiagonal();

  // The prior at the fix's stamp.
  Node prior{stamp, {}, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  std::size_t insert_at = history_.size();
  if (!history_.empty()) {
    // Nodes before the first fix carry no state to start from.
    if (stamp < history_.front().t || (initialised_ && stamp < first_fix_stamp_)) return FixResult::RejectedTooOld;
    std::size_t i = history_.size() - 1;
    while (i > 0 && history_[i].t > stamp) --i;
    insert_at = i + 1;
    const Node& a = history_[i];
    if (i + 1 < history_.size()) {
      // Odometry interpolated at the fix's stamp.
      const Node& b = history_[i + 1];
      const double f = (stamp - a.t) / (b.t - a.t);
      prior.odom.x = a.odom.x + f * (b.odom.x - a.odom.x);
      prior.odom.y = a.odom.y + f * (b.odom.y - a.odom.y);
      prior.odom.yaw = wrapAngle(a.odom.yaw + f * angleDiff(b.odom.yaw, a.odom.yaw));
      propagate(a, prior);
    } else {
      // After the newest odometry: the motion since is unknown.
      prior.odom = a.odom;
      propagate(a, prior);
      randomWalk(prior.P, stamp - a.t);
    }
  } else if (initialised_) {
    prior.x = last_.x;
    prior.P = last_.P;
    randomWalk(prior.P, stamp - last_.t);
  }

  FixResult result = FixResult::Accepted;
  if (!initialised_) {
    prior.x = z;
    prior.P = R;
    result = FixResult::Initialised;
  } else {
    Eigen::Vector3d nu = z - prior.x;
    nu.z() = angleDiff(z.z(), prior.x.z());
    const Eigen::Matrix3d S = prior.P + R;
    const double d2 = nu.dot(S.ldlt().solve(nu));
    if (d2 > p_.gate_chi2) {
      if (++rejections_ <= p_.max_consecutive_rejections) return FixResult::RejectedOutlier;
      prior.x = z;
      prior.P = R;
      result = FixResult::Reinitialised;
    } else {
      const Eigen::Matrix3d K = prior.P * S.inverse();
      prior.x += K * nu;
      prior.x.z() = wrapAngle(prior.x.z());
      prior.P = (Eigen::Matrix3d::Identity() - K) * prior.P;
      prior.P = 0.5 * (prior.P + prior.P.transpose());
    }
  }
  rejections_ = 0;
  if (result == FixResult::Initialised || result == FixResult::Reinitialised) first_fix_stamp_ = stamp;
  initialised_ = true;
  last_fix_stamp_ = std::max(last_fix_stamp_, stamp);

  if (history_.empty()) {
    if (stamp >= last_.t) last_ = prior;
    return result;
  }
  // Insert the corrected node and replay the later odometry from it.
  history_.insert(history_.begin() + static_cast<std::ptrdiff_t>(insert_at), prior);
  for (std::size_t k = insert_at + 1; k < history_.size(); ++k) propagate(history_[k - 1], history_[k]);
  prune();
  return result;
}

RobotEstimate RobotPoseFilter::estimate(double now) const {
  RobotEstimate e;
  if (!initialised_) return e;
  const Node& n = history_.empty() ? last_ : history_.back();
  e.valid = true;
  e.pose = {n.x.x(), n.x.y(), n.x.z()};
  e.covariance = n.P;
  randomWalk(e.covariance, now - n.t);
  e.fix_age = last_fix_stamp_ >= 0 ? now - last_fix_stamp_ : 1e300;
  e.odometry_age = have_odometry_ ? now - last_odom_stamp_ : 1e300;
  return e;
}

RobotEstimate RobotPoseFilter::estimateAt(double stamp) const {
  RobotEstimate e = estimate(stamp);
  if (!e.valid || history_.size() < 2 || stamp >= history_.back().t) return e;
  std::size_t i = history_.size() - 1;
  while (i > 0 && history_[i - 1].t > stamp) --i;
  const Node& b = history_[i];
  if (i == 0 || stamp <= history_.front().t) {
    e.pose = {b.x.x(), b.x.y(), b.x.z()};
    e.covariance = b.P;
    return e;
  }
  const Node& a = history_[i - 1];
  const double f = (stamp - a.t) / std::max(1e-12, b.t - a.t);
  e.pose = {a.x.x() + f * (b.x.x() - a.x.x()), a.x.y() + f * (b.x.y() - a.x.y()),
            wrapAngle(a.x.z() + f * angleDiff(b.x.z(), a.x.z()))};
  e.covariance = a.P + f * (b.P - a.P);
  return e;
}

}  // namespace cp::perception
