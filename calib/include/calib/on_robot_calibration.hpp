#pragma once
// The onboard camera's pose on the robot (the scene's `camera.on_robot`,
// core/tag_mount.hpp) from anchor tags of known world pose, seen while the
// robot stands still at known poses.
//
// The camera is rigid on the robot, so every anchor corner of every view,
// carried into the robot frame of its view (p_robot = T_world_robot^-1 *
// p_world), belongs to one point set fixed to the camera: one joint PnP over
// the union gives T_optical_robot. Views at different robot poses check each
// other: a wrong robot pose (or a misplaced anchor) no longer fits the common
// camera pose and shows as a large reprojection error in its view. With a
// single view nothing can check the robot pose: its error passes into the
// result unseen (a warning says so).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/camera_info.hpp"
#include "core/geometry.hpp"
#include "core/tag_mount.hpp"
#include "perception/camera_model.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::calib {

/// A camera body pose in the robot frame, as `camera.on_robot` is written
/// (REP-103; metres and radians; R = Rz(yaw) Ry(pitch) Rx(roll), pitch > 0
/// looks down).
struct CameraBodyPose {
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
  /// T_robot_optical, i.e. cp::cameraOpticalPose of these numbers.
  Eigen::Isometry3d opticalPose() const;
};

/// The body pose whose cameraOpticalPose() is T_robot_optical (the inverse
/// of cp::cameraOpticalPose; yaw and roll in (-pi, pi], pitch in [-pi/2, pi/2]).
CameraBodyPose bodyPoseFromOptical(const Eigen::Isometry3d& T_robot_optical);

/// T_world_robot of a robot standing on the floor at `pose` (robot frame
/// origin on the floor, z up).
Eigen::Isometry3d robotOnFloor(const Pose2& pose);

/// The scene's anchors as tags posed in the world (perception::anchorPose:
/// whatever mounting the layout supports). The calibration needs nothing else
/// of an anchor than this.
std::vector<TagMount3d> worldAnchors(const perception::TagLayout& layout);

/// One anchor seen in one view: its corners in the world and where they
/// appear in the image (OpenCV pixel convention, distorted, as seen).
struct AnchorSighting {
  int id = -1;
  std::array<Eigen::Vector3d, 4> world{};
  std::array<cv::Point2d, 4> pixels{};
};

/// One image taken with the robot standing at `robot` (world frame).
struct RobotView {
  std::string source;  ///< the image's name, for messages
  Pose2 robot;
  std::vector<AnchorSighting> anchors;
};

struct OnRobotParams {
  /// Refuse when the RMS reprojection error over all corners exceeds this, px.
  double max_reprojection_px = 1.5;
  /// Refuse when one view's RMS error exceeds this, px: its robot pose is
  /// wrong, the robot moved, or an anchor it sees is misplaced.
  double max_view_error_px = 3.0;
  /// Corner noise assumed for the uncertainty of the result, px (the measured
  /// residual is used when it is larger): a fit that happens to be exact on
  /// few corners must not look certain.
  double corner_noise_px = 0.5;
  /// Refuse when the views leave the camera position uncertain by more than
  /// this (1 sigma, any axis), metres: too few, too small or too distant
  /// anchors for the result to be worth writing.
  double max_position_sd_m = 0.01;
  /// Same for roll, pitch and yaw, degrees.
  double max_angle_sd_deg = 0.5;
  /// Detections below this decision margin, or with more corrected bits than
  /// max_hamming, are ignored (poorly located corners).
  double min_decision_margin = 20.0;
  int max_hamming = 1;
  /// The complete search at full resolution: calibration is not time critical.
  perception::DetectorParams detector = perception::DetectorParams::stillImage();
};

struct RobotViewReport {
  std::string source;
  Pose2 robot;
  std::vector<int> anchor_ids;
  double rms_px = 0.0;  ///< its corners' reprojection error under the result
  /// Its error under the camera pose fitted to the other views alone (with 3
  /// or more views; else 0): a view whose robot pose is wrong drags the joint
  /// fit and spreads its error over all views, but stands out clearly here.
  double leave_one_out_px = 0.0;
};

struct OnRobotResult {
  CameraBodyPose on_robot;
  Eigen::Isometry3d T_robot_optical = Eigen::Isometry3d::Identity();
  double reprojection_error_px = 0.0;  ///< RMS over every corner of every view
  /// 1-sigma uncertainty of each of on_robot's six numbers (metres, radians),
  /// from the fit's Jacobian at max(corner_noise_px, measured residual).
  CameraBodyPose standard_deviation;
  int corners = 0;
  std::vector<RobotViewReport> views;
  std::vector<std::string> warnings;
  std::string refusal;  ///< non-empty: do not use the result, and why

  bool acceptable() const { return refusal.empty(); }
};

/// The joint fit over every view and its verdict. Throws InputError when no
/// view has an anchor.
OnRobotResult solveOnRobot(const std::vector<RobotView>& views, const perception::CameraModel& camera,
                           const OnRobotParams& params = {});

/// Detects the scene's anchors in images and collects the views.
class OnRobotCalibrator {
 public:
  /// Throws InputError when the layout has no anchors.
  OnRobotCalibrator(const perception::TagLayout& layout, const CameraIntrinsics& intrinsics,
                    OnRobotParams params = {});
  ~OnRobotCalibrator();
  OnRobotCalibrator(const OnRobotCalibrator&) = delete;
  OnRobotCalibrator& operator=(const OnRobotCalibrator&) = delete;

  /// Detects the anchors in `frame`, taken with the robot at `robot`; returns
  /// the view. InputError naming `source` when the frame is empty, its size is
  /// not the intrinsics', or no anchor is in it (a view without anchors is a
  /// wrong image or a camera looking elsewhere, not something to skip).
  const RobotView& addView(const cv::Mat& frame, const Pose2& robot, const std::string& source);

  const std::vector<RobotView>& views() const { return views_; }
  OnRobotResult estimate() const { return solveOnRobot(views_, camera_, params_); }

  /// `frame` (BGR) of view `index` with the detected corners (green) and every
  /// anchor reprojected through the result (red) and labelled.
  cv::Mat drawResult(const cv::Mat& frame, std::size_t index, const OnRobotResult& result) const;

 private:
  std::string family_;
  std::vector<TagMount3d> anchors_;
  perception::CameraModel camera_;
  OnRobotParams params_;
  std::unique_ptr<perception::TagDetector> detector_;
  std::vector<RobotView> views_;
};

/// Writes on_robot.yaml atomically: `on_robot: {x, y, z, roll, pitch, yaw}`
/// (the scene key's value), `standard_deviation`, `reprojection_error_px`,
/// `intrinsics` and the views used. Throws InputError naming the file.
void saveOnRobotCalibration(const OnRobotResult& result, const std::string& intrinsics_file,
                            const std::filesystem::path& file);

/// `on_robot: {x: ..., y: ..., z: ..., roll: ..., pitch: ..., yaw: ...}`, to
/// paste under the scene's `camera:`.
std::string onRobotSceneLine(const CameraBodyPose& pose);

}  // namespace cp::calib
