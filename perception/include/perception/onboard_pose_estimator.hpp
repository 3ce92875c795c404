#pragma once
// Tag detections of one frame of a camera on the robot -> the object's pose
// relative to the robot and, when anchors are in view, the robot's pose in
// the world. Poses follow core/tag_mount.hpp: the camera sits at
// T_robot_optical (cp::cameraOpticalPose of the scene's camera.on_robot), the
// object's face tags at T_object_tag (object frame: origin at its
// bounding-circle centre on the floor, x along its yaw), anchors at
// T_world_tag (floor or wall).
//
//   object: a face tag's full pose (PnP) -> T_robot_object = T_robot_optical
//           * T_optical_tag * T_object_tag^-1 -> the bounding-circle centre;
//           the top tag (tags.object, face up at its height) when no face
//           tag is seen.
//   robot:  the anchors' joint PnP -> T_world_optical -> T_world_robot =
//           T_world_optical * T_robot_optical^-1 (planar part).
#include <Eigen/Geometry>

#include <vector>

#include "core/geometry.hpp"
#include "perception/camera_model.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::perception {

/// One onboard frame.
struct OnboardObservation {
  double stamp = -1;
  bool object_seen = false;
  cp::Pose2 object;           ///< robot frame: the object's bounding-circle centre and yaw
  int object_tag_id = -1;     ///< the tag it came from
  double object_range = 0;    ///< m, camera to that tag (the fix's noise grows with it)
  bool robot_in_world_seen = false;
  cp::Pose2 robot_in_world;
  double anchor_reprojection_px = 0;
  double anchor_range = 0;    ///< m, camera to the nearest anchor used
  std::vector<int> anchors_seen;
};

class OnboardPoseEstimator {
 public:
  OnboardPoseEstimator(const CameraModel& camera, const TagLayout& layout, const Eigen::Isometry3d& T_robot_optical,
                       const PoseEstimatorParams& params = {});
  OnboardObservation estimate(const std::vector<TagDetection>& detections, double stamp) const;

  const Eigen::Isometry3d& robotToOptical() const { return T_robot_optical_; }
  const CameraModel& camera() const { return camera_; }

 private:
  bool objectFromFace(const TagDetection& det, const TagMount3d& face, OnboardObservation& obs) const;

  CameraModel camera_;
  TagLayout layout_;
  Eigen::Isometry3d T_robot_optical_;
  PoseEstimatorParams params_;
};

/// The planar pose (x, y, yaw of its x axis) of a 3-D pose.
cp::Pose2 planarPose(const Eigen::Isometry3d& T);

}  // namespace cp::perception
