#include "perception/onboard_pose_estimator.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_pose.hpp"

namespace cp::perception {

cp::Pose2 planarPose(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d fwd = T.linear().col(0);
  return {T.translation().x(), T.translation().y(), std::atan2(fwd.y(), fwd.x())};
}

OnboardPoseEstimator::OnboardPoseEstimator(const CameraModel& camera, const TagLayout& layout,
                                           const Eigen::Isometry3d& T_robot_optical, const PoseEstimatorParams& params)
    : camera_(camera), layout_(layout), T_robot_optical_(T_robot_optical), params_(params) {}

bool OnboardPoseEstimator::objectFromFace(const TagDetection& det, const TagMount3d& face,
                                          OnboardObservation& obs) const {
  const Eigen::Isometry3d T_optical_tag = estimateTagPose(det, face.size, camera_);
  if (!T_optical_tag.matrix().allFinite() || T_optical_tag.translation().z() <= 0.0) return false;
  Eigen::Isometry3d T_robot_tag = T_robot_optical_ * T_optical_tag;
  // The tag's height is known (the object stands on the floor): where the
  // ray through its centre is steep enough, the height fixes the range
  // better than the PnP depth of a small tag does.
  const Eigen::Vector3d origin = T_robot_optical_.translation();
  const Eigen::Vector3d ray = (T_robot_tag.translation() - origin).normalized();
  const double tag_z = face.T_parent_tag.translation().z();
  if (std::abs(ray.z()) > 0.15) {
    const double t = (tag_z - origin.z()) / ray.z();
    if (t > 0.0) T_robot_tag.translation() = origin + t * ray;
  }
  // The object stands upright: its yaw from the tag's outward normal (the
  // PnP's best-determined direction for a tag seen face on), its centre
  // from the tag's centre carried back along the face's offset.
  const Eigen::Vector3d n_robot = T_robot_tag.linear().col(2);
  const Eigen::Vector3d n_object = face.T_parent_tag.linear().col(2);
  const double yaw = std::atan2(n_robot.y(), n_robot.x()) - std::atan2(n_object.y(), n_object.x());
  const cp::Pose2 rot{0, 0, yaw};
  const Eigen::Vector3d t_face = face.T_parent_tag.translation();
  const cp::Vec2 centre = cp::Vec2(T_robot_tag.translation().x(), T_robot_tag.translation().y()) -
                          rot.rotateToWorld(cp::Vec2(t_face.x(), t_face.y()));
  const double range = (T_robot_tag.translation() - origin).norm();
  if (!std::isfinite(centre.x()) || !std::isfinite(centre.y()) || !std::isfinite(yaw)) return false;
  // With several faces in view, the nearest gives the best fix.
  if (obs.object_seen && range >= obs.object_range) return true;
  obs.object_seen = true;
  obs.object = {centre.x(), centre.y(), rot.yaw};
  obs.object_tag_id = det.id;
  obs.object_range = range;
  return true;
}

OnboardObservation OnboardPoseEstimator::estimate(const std::vector<TagDetection>& detections, double stamp) const {
  OnboardObservation obs;
  obs.stamp = stamp;
  std::vector<TagDetection> anchors;
  const TagDetection* top = nullptr;
  for (const auto& d : detections) {
    if (!acceptDetection(d, layout_.family, params_)) continue;
    if (const TagMount3d* face = layout_.findObjectFace(d.id)) {
      objectFromFace(d, *face, obs);
    } else if (d.id == layout_.object.id) {
      if (!top || d.decision_margin > top->decision_margin) top = &d;
    } else if (layout_.findAnchor(d.id)) {
      anchors.push_back(d);
    }
  }
  if (!obs.object_seen && top) {
    TagFix fix;
    if (fixMountedTag(*top, layout_.object, camera_, T_robot_optical_, params_, fix)) {
      const cp::Pose2 body = layout_.object.bodyPoseFromTag(fix.tag_centre, fix.tag_yaw);
      obs.object_seen = true;
      obs.object = body;
      obs.object_tag_id = top->id;
      obs.object_range = (Eigen::Vector3d(fix.tag_centre.x(), fix.tag_centre.y(), layout_.object.height) -
                          T_robot_optical_.translation())
                             .norm();
    }
  }
  if (!anchors.empty()) {
    try {
      const FloorCalibration cam = estimateFloorFromAnchors(anchors, layout_, camera_);
      obs.anchors_seen = cam.anchor_ids;
      obs.anchor_reprojection_px = cam.reprojection_error_px;
      obs.anchor_range = 1e9;
      for (int id : cam.anchor_ids)
        obs.anchor_range = std::min(
            obs.anchor_range, (layout_.findAnchor(id)->pose().translation() - cam.T_world_camera.translation()).norm());
      if (cam.reprojection_error_px <= params_.max_anchor_reprojection_px) {
        obs.robot_in_world = planarPose(cam.T_world_camera * T_robot_optical_.inverse());
        obs.robot_in_world_seen = isFinite(obs.robot_in_world);
      }
    } catch (const InputError&) {
      // A degenerate anchor view (PnP failed): no robot fix from this frame.
    }
  }
  return obs;
}

}  // namespace cp::perception
