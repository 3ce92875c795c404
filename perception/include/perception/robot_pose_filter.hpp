#pragma once
// The robot's planar pose fused from camera fixes and wheel odometry with an
// extended Kalman filter. Odometry drives the prediction (robot-frame
// increments between odometry samples); camera fixes correct it. Fixes arrive
// late (exposure, transfer, detection): each one is applied at its own stamp
// on a short history of odometry and the later odometry is re-applied, so a
// 50-100 ms latency costs no accuracy. Without odometry the filter is a
// random walk corrected by the fixes. Outliers are gated (Mahalanobis); a run
// of rejected fixes means the filter is lost and it restarts at the camera.
#include <Eigen/Core>

#include <deque>

#include "core/geometry.hpp"

namespace cp::perception {

struct RobotFilterParams {
  /// Odometry translation noise: sigma (m) per metre driven (slip, wheel radius).
  double odom_noise_per_metre = 0.03;
  /// Odometry rotation noise: sigma (rad) per radian turned.
  double odom_noise_per_radian = 0.03;
  /// Rotation noise from translating: sigma (rad) per metre driven.
  double odom_yaw_noise_per_metre = 0.02;
  /// Odometry noise that grows with time, whatever the motion (heading bias
  /// of the gyro-free wheel odometry, slip while pushing): m and rad per sqrt(s).
  double odom_noise_position_per_sqrt_s = 0.01;
  double odom_noise_yaw_per_sqrt_s = 0.03;
  /// Motion unknown (no odometry): position random walk, m per sqrt(s). Sized
  /// for a base that moves at up to ~0.3 m/s.
  double random_walk_position = 0.25;
  /// Motion unknown: heading random walk, rad per sqrt(s).
  double random_walk_yaw = 0.6;
  /// Camera fix noise: position sigma (m) and heading sigma (rad).
  double fix_position_sigma = 0.005;
  double fix_yaw_sigma = 0.01;
  /// Mahalanobis gate for a fix (chi-square, 3 dof; 16.3 = 99.9 %).
  double gate_chi2 = 16.3;
  /// This many rejected fixes in a row restart the filter at the next fix.
  int max_consecutive_rejections = 8;
  /// Odometry kept for late fixes (s); a fix older than this is dropped.
  double history_seconds = 1.5;
};

/// Why a fix was or was not used.
enum class FixResult { Accepted, Initialised, RejectedOutlier, RejectedTooOld, RejectedInvalid, Reinitialised };
const char* toString(FixResult r);

struct RobotEstimate {
  bool valid = false;  ///< false until the first camera fix
  cp::Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double fix_age = 1e300;       ///< s since the stamp of the last accepted camera fix
  double odometry_age = 1e300;  ///< s since the last odometry sample
  /// s since any information about the robot (fix or odometry): what the
  /// safety layer's staleness timeout compares against.
  double age() const { return std::min(fix_age, odometry_age); }
};

class RobotPoseFilter {
 public:
  explicit RobotPoseFilter(const RobotFilterParams& params = {});

  /// An odometry pose (its own frame, e.g. Robotino /data/odometry [x, y, phi])
  /// at `stamp`. Stamps must increase; an older or repeated stamp is ignored.
  void addOdometry(double stamp, const cp::Pose2& odom);
  /// A camera fix of the robot's world pose taken at `stamp` (may be older
  /// than the latest odometry), with its own noise (sigmas <= 0: the
  /// parameters' fix_position_sigma / fix_yaw_sigma; an onboard fix from
  /// distant anchors is far less precise than an overhead one).
  FixResult addFix(double stamp, const cp::Pose2& measured, double position_sigma = 0.0, double yaw_sigma = 0.0);
  /// The estimate at `now` (>= the latest stamp seen; the uncertainty grows
  /// over the gap).
  RobotEstimate estimate(double now) const;
  /// The pose the filter holds for a past `stamp` (interpolated between the
  /// odometry nodes around it; the newest pose for a later stamp, the oldest
  /// kept for an earlier one): where the robot was when a late frame was
  /// taken. Ages as estimate(stamp).
  RobotEstimate estimateAt(double stamp) const;
  void reset();

 private:
  struct Node {
    double t;
    cp::Pose2 odom;
    Eigen::Vector3d x;
    Eigen::Matrix3d P;
  };
  void propagate(const Node& from, Node& to) const;
  void randomWalk(Eigen::Matrix3d& P, double dt) const;
  void prune();

  RobotFilterParams p_;
  std::deque<Node> history_;  // odometry nodes with the filter state after each
  bool initialised_ = false;
  bool have_odometry_ = false;
  // Without odometry: the state at the last fix.
  Node last_;
  double last_fix_stamp_ = -1;
  double first_fix_stamp_ = -1;
  double last_odom_stamp_ = -1;
  int rejections_ = 0;
};

}  // namespace cp::perception
