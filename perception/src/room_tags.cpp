#include "perception/room_tags.hpp"

#include <algorithm>

namespace cp::perception {

RoomTagTracker::RoomTagTracker(const TagLayout& layout, std::vector<RoomTagSpec> objects,
                               const PoseEstimatorParams& params)
    : mount_(layout.object), family_(layout.family), objects_(std::move(objects)), params_(params), fixes_(objects_.size()) {}

void RoomTagTracker::addFrame(const std::vector<TagDetection>& detections, const CameraModel& camera,
                              const Eigen::Isometry3d& T_world_camera, double stamp) {
  std::vector<Fix> frame(objects_.size());
  for (const TagDetection& d : detections) {
    if (!acceptDetection(d, family_, params_)) continue;
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (objects_[i].id != d.id) continue;
      TagMount m = mount_;
      m.id = d.id;
      m.height = objects_[i].height;
      TagFix fix;
      // Of two candidates for one id (a reflection, a second print) the more
      // confident decode.
      if (!fixMountedTag(d, m, camera, T_world_camera, params_, fix) ||
          (frame[i].seen && fix.decision_margin <= frame[i].margin))
        continue;
      frame[i] = Fix{true, m.bodyPoseFromTag(fix.tag_centre, fix.tag_yaw), stamp, fix.decision_margin};
    }
  }
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (frame[i].seen && !(fixes_[i].seen && fixes_[i].stamp > stamp)) fixes_[i] = frame[i];
}

std::vector<RoomObjectEstimate> RoomTagTracker::at(double now) const {
  std::vector<RoomObjectEstimate> out(objects_.size());
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    RoomObjectEstimate& e = out[i];
    e.id = objects_[i].id;
    e.radius = objects_[i].radius;
    if (!fixes_[i].seen) continue;
    e.valid = true;
    e.position = fixes_[i].body.position();
    e.yaw = fixes_[i].body.yaw;
    e.age = std::max(0.0, now - fixes_[i].stamp);
  }
  return out;
}

}  // namespace cp::perception
