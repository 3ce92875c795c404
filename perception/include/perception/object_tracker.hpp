#pragma once
// The object's position with a constant-velocity Kalman filter: it smooths
// the camera's fixes, bridges short dropouts, and rejects fixes that jump
// further than the object can move (a mis-detection, a reflection, the tag of
// another object). A run of rejected fixes means the object really moved
// (picked up and put down): the tracker restarts there.
#include <Eigen/Core>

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
  /// A fix at `stamp`. A fix older than the last accepted one is dropped
  /// (RejectedTooOld): it carries no news for a constant-velocity model.
  /// `sigma` > 0: this fix's own noise (m) instead of fix_sigma.
  FixResult addFix(double stamp, const cp::Vec2& position, double sigma = 0.0);
  ObjectEstimate estimate(double now) const;
  void reset();

 private:
  void predict(Eigen::Vector4d& x, Eigen::Matrix4d& P, double dt) const;
  ObjectTrackerParams p_;
  bool initialised_ = false;
  double t_ = -1;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();  // x, y, vx, vy
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity();
  int rejections_ = 0;
};

}  // namespace cp::perception
