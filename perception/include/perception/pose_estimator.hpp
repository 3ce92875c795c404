#pragma once
// Tag detections of one frame -> the robot's and the object's planar poses.
// Overhead mount: the camera's pose over the floor (floor.yaml or anchors)
// places each tag on its known height plane. (The onboard mount:
// onboard_pose_estimator.hpp.)
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "perception/camera_model.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::perception {

enum class CameraMount { Overhead, Onboard };

/// "overhead" | "onboard"; InputError naming `where` otherwise.
CameraMount parseCameraMount(const std::string& text, const std::string& where);

/// Which detections are believed. A tag is ignored when it fails any test.
struct PoseEstimatorParams {
  /// Largest number of corrected bit errors accepted (0..2). 1 trades a little
  /// recall for far fewer false ids in clutter.
  int max_hamming = 1;
  /// Smallest libapriltag decision margin accepted (weak decodes are often
  /// partly occluded tags whose corners are wrong).
  double min_decision_margin = 15.0;
  /// Largest relative difference between a tag's edge measured on its height
  /// plane and its nominal size: a wrong `height` in the scene, a warped tag
  /// or a mis-detection shows up here first.
  double max_size_error = 0.15;
  /// Onboard: largest RMS reprojection error (px) of anchors for the robot's
  /// world pose to be used (onboard_pose_estimator.hpp).
  double max_anchor_reprojection_px = 3.0;
};

/// A tag placed on its plane, with the numbers that say how good it is.
struct TagFix {
  bool seen = false;
  cp::Vec2 tag_centre = cp::Vec2::Zero();  ///< in the estimator's frame
  double tag_yaw = 0;                      ///< the tag's top direction
  double decision_margin = 0;
  double size_error = 0;
};

/// One overhead frame's worth of poses (world frame).
struct OverheadObservation {
  double stamp = -1;
  bool robot_seen = false;
  cp::Pose2 robot;       ///< from the robot tag and its mounting
  TagFix robot_tag;
  bool object_seen = false;
  TagFix object_tag;     ///< the object's position is its bounding-circle centre, see ObjectFootprint
  /// rad: the object's yaw, its tag's top direction less the mount's
  /// yaw_offset (an unknown object's body frame is its tag's).
  double object_yaw = 0;
  std::vector<int> anchors_seen;
};

class OverheadPoseEstimator {
 public:
  OverheadPoseEstimator(const CameraModel& camera, const TagLayout& layout, const FloorCalibration& floor,
                        const PoseEstimatorParams& params = {});
  OverheadObservation estimate(const std::vector<TagDetection>& detections, double stamp) const;

  const FloorCalibration& floor() const { return floor_; }
  void setFloor(const FloorCalibration& floor) { floor_ = floor; }
  const CameraModel& camera() const { return camera_; }
  const TagLayout& layout() const { return layout_; }

 private:
  CameraModel camera_;
  TagLayout layout_;
  FloorCalibration floor_;
  PoseEstimatorParams params_;
};

/// True when `det` passes the hamming and decision-margin tests of `params`.
bool acceptDetection(const TagDetection& det, const std::string& family, const PoseEstimatorParams& params);

/// Places a mounted tag on its height plane of the frame F; fills `fix` and
/// returns whether it passed the size test.
bool fixMountedTag(const TagDetection& det, const TagMount& mount, const CameraModel& camera,
                   const Eigen::Isometry3d& T_frame_camera, const PoseEstimatorParams& params, TagFix& fix);

}  // namespace cp::perception
