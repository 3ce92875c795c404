#include "perception/pose_estimator.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "perception/tag_pose.hpp"

namespace cp::perception {

CameraMount parseCameraMount(const std::string& text, const std::string& where) {
  if (text == "overhead") return CameraMount::Overhead;
  if (text == "onboard") return CameraMount::Onboard;
  throw InputError(where + ": unknown camera mount '" + text + "' (overhead or onboard)");
}

bool acceptDetection(const TagDetection& det, const std::string& family, const PoseEstimatorParams& params) {
  if (!det.family.empty() && det.family != family) return false;
  return det.hamming <= params.max_hamming && det.decision_margin >= params.min_decision_margin;
}

bool fixMountedTag(const TagDetection& det, const TagMount& mount, const CameraModel& camera,
                   const Eigen::Isometry3d& T_frame_camera, const PoseEstimatorParams& params, TagFix& fix) {
  const PlanarTag t = locateTagOnPlane(det, camera, T_frame_camera, mount.height, mount.size);
  if (!t.valid || std::abs(t.size_error) > params.max_size_error) return false;
  fix.seen = true;
  fix.tag_centre = t.center;
  fix.tag_yaw = t.yaw;
  fix.decision_margin = det.decision_margin;
  fix.size_error = t.size_error;
  return true;
}

OverheadPoseEstimator::OverheadPoseEstimator(const CameraModel& camera, const TagLayout& layout,
                                             const FloorCalibration& floor, const PoseEstimatorParams& params)
    : camera_(camera), layout_(layout), floor_(floor), params_(params) {}

OverheadObservation OverheadPoseEstimator::estimate(const std::vector<TagDetection>& detections, double stamp) const {
  OverheadObservation obs;
  obs.stamp = stamp;
  for (const auto& d : detections) {
    if (!acceptDetection(d, layout_.family, params_)) continue;
    // With two candidates for one id (a reflection, a second print), keep the
    // more confident decode.
    if (d.id == layout_.robot.id) {
      TagFix fix;
      if (fixMountedTag(d, layout_.robot, camera_, floor_.T_world_camera, params_, fix) &&
          (!obs.robot_seen || fix.decision_margin > obs.robot_tag.decision_margin)) {
        obs.robot_seen = true;
        obs.robot_tag = fix;
        obs.robot = layout_.robot.bodyPoseFromTag(fix.tag_centre, fix.tag_yaw);
      }
    } else if (d.id == layout_.object.id) {
      TagFix fix;
      if (fixMountedTag(d, layout_.object, camera_, floor_.T_world_camera, params_, fix) &&
          (!obs.object_seen || fix.decision_margin > obs.object_tag.decision_margin)) {
        obs.object_seen = true;
        obs.object_tag = fix;
        obs.object_yaw = layout_.object.bodyPoseFromTag(fix.tag_centre, fix.tag_yaw).yaw;
      }
    } else if (layout_.findAnchor(d.id)) {
      obs.anchors_seen.push_back(d.id);
    }
  }
  return obs;
}

}  // namespace cp::perception
