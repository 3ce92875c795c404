#pragma once
// The object's position with a constant-velocity Kalman filter: it smooths
// the camera's fixes, bridges short dropouts, and rejects fixes that jump
// further than the object can move (a mis-detection, a reflection, the tag of
// another object). A run of rejected fixes means the object really moved
// (picked up and put down): the tracker restarts there. Fixes may arrive
// out of order (two cameras, each with its own latency): a late one is
// filtered in at its own stamp and the later fixes are applied again.
#include <Eigen/Core>

#include <deque>

#include "core/geometry.hpp"
#include "perception/robot_pose_filter.hpp"  // FixResult

namespace cp::perception {

struct ObjectTrackerParams {
  /// Acceleration noise (m/s^2): how abruptly a pushed object may change speed.
  double accel_sigma = 0.8;
  /// Camera fix noise (m).
  double fix_sigma = 0.005;
  /// Mahalanobis gate (chi-square, 2 dof; 13.8 = 99.9 %).
  double gate_chi2 = 13.8;
  /// This many rejected fixes in a row restart the tracker at the next fix.
  int max_consecutive_rejections = 6;
  /// Velocity is extrapolated for at most this long (s); after that the
  /// object is assumed to stop (pushed objects stop when not pushed).
  double max_extrapolation = 0.5;
  /// Initial velocity uncertainty (m/s).
  double initial_velocity_sigma = 0.3;
  /// s of accepted fixes kept for late fixes: one up to this much older
  /// than the newest is filtered in at its stamp (an onboard webcam's
  /// frames arrive later than the overhead camera's); older: dropped.
  double history_seconds = 1.0;
};

struct ObjectEstimate {
  bool valid = false;
  cp::Vec2 position = cp::Vec2::Zero();  ///< world, bounding-circle centre
  cp::Vec2 velocity = cp::Vec2::Zero();
  Eigen::Matrix2d position_covariance = Eigen::Matrix2d::Identity();
  double age = 1e300;  ///< s since the stamp of the last accepted fix
};

class ObjectTracker {
 public:
  explicit ObjectTracker(const ObjectTrackerParams& params = {});
  /// A fix at `stamp`. One older than the last accepted fix (another
  /// camera's, with a longer latency) is gated and filtered in at its own
  /// stamp, and the later fixes are applied again on top; one older than
  /// the kept history (history_seconds) is dropped (RejectedTooOld).
  /// `sigma` > 0: this fix's own noise (m) instead of fix_sigma.
  FixResult addFix(double stamp, const cp::Vec2& position, double sigma = 0.0);
  ObjectEstimate estimate(double now) const;
  void reset();

 private:
  /// An accepted fix and the state right after it.
  struct Step {
    double t;
    cp::Vec2 z;
    double r2;
    Eigen::Vector4d x;
    Eigen::Matrix4d P;
  };
  void predict(Eigen::Vector4d& x, Eigen::Matrix4d& P, double dt) const;
  /// The Kalman update of (x, P) by fix z of variance r2 (no gate).
  void correct(Eigen::Vector4d& x, Eigen::Matrix4d& P, const cp::Vec2& z, double r2) const;
  /// Squared Mahalanobis distance of z from (x, P).
  double gateDistance(const Eigen::Vector4d& x, const Eigen::Matrix4d& P, const cp::Vec2& z, double r2) const;
  FixResult addLateFix(double stamp, const cp::Vec2& z, double r2);
  void prune();
  ObjectTrackerParams p_;
  std::deque<Step> history_;  // accepted fixes, oldest first; the last is (t_, x_, P_)
  bool initialised_ = false;
  double t_ = -1;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();  // x, y, vx, vy
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity();
  int rejections_ = 0;
};

}  // namespace cp::perception
