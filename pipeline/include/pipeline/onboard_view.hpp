#pragma once
// One camera on the robot: each frame -> the frame check -> tag detection
// over the whole (small) image -> perception's OnboardPoseEstimator (the
// object relative to the robot from its face or top tag, the robot in the
// world from the anchors in view). The VisionTracker fuses what it sees.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <optional>

#include "core/camera_info.hpp"
#include "core/geometry.hpp"
#include "perception/camera_model.hpp"
#include "perception/frame_check.hpp"
#include "perception/onboard_pose_estimator.hpp"
#include "perception/perception_config.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::pipeline {

/// The camera on the robot: its intrinsics and T_robot_optical (core/tag_mount.hpp).
struct OnboardCameraSpec {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_robot_optical = Eigen::Isometry3d::Identity();
};

class OnboardView {
 public:
  OnboardView(const OnboardCameraSpec& spec, const perception::TagLayout& layout,
              const perception::PerceptionConfig& perception);

  /// The observation of one frame taken at `stamp`; nullopt when the frame
  /// check refuses it (counted).
  std::optional<perception::OnboardObservation> observe(const cv::Mat& frame, double stamp);
  /// Pixel of a world point seen with the robot at `robot` (distortion
  /// included); false behind the camera.
  bool project(const Eigen::Vector3d& p_world, const Pose2& robot, cv::Point& px) const;

  int framesProcessed() const { return frames_; }
  int framesRefused() const { return refused_; }

 private:
  perception::CameraModel camera_;
  Eigen::Isometry3d T_robot_optical_;
  perception::TagDetector detector_;
  perception::OnboardPoseEstimator estimator_;
  perception::FrameLimits limits_;
  int frames_ = 0, refused_ = 0;
};

}  // namespace cp::pipeline
