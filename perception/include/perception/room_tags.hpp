#pragma once
// Every object of a room by its tag (overhead camera): each tag of the
// room's list placed on its object's top plane gives that object's position
// (its body origin, carried from the tag by the mount's offset), its yaw
// (the tag's, less the mount's yaw_offset: an unknown object's body frame is
// its tag's) and, with the radius it was given, its footprint; each with the
// age of its last fix. The pushed object keeps its own, finer estimate
// (StateEstimator); this is the room as the planner looks at it.
#include <limits>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "perception/camera_model.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::perception {

/// One object of the room: its tag id, the height of its top (the tag's
/// plane) and its bounding radius.
struct RoomTagSpec {
  int id = -1;
  double height = 0.2;
  double radius = 0.15;
};

struct RoomObjectEstimate {
  int id = -1;
  bool valid = false;  ///< false until its tag was first seen
  cp::Vec2 position = cp::Vec2::Zero();
  double yaw = std::numeric_limits<double>::quiet_NaN();
  double radius = 0.0;
  double age = std::numeric_limits<double>::infinity();  ///< s since its tag's last fix
};

class RoomTagTracker {
 public:
  /// Every object carries its tag as `layout.object` is mounted (size,
  /// offset, yaw_offset), of `layout.family`; `objects`: the room's, in its
  /// order.
  RoomTagTracker(const TagLayout& layout, std::vector<RoomTagSpec> objects, const PoseEstimatorParams& params = {});

  /// The detections of one overhead frame taken at `stamp`; a tag fix must
  /// pass the size test on its object's plane (a wrong height or a
  /// mis-detection does not move the object).
  void addFrame(const std::vector<TagDetection>& detections, const CameraModel& camera,
                const Eigen::Isometry3d& T_world_camera, double stamp);

  /// Every object of the room, in its order, at `now`.
  std::vector<RoomObjectEstimate> at(double now) const;

 private:
  TagMount mount_;
  std::string family_;
  std::vector<RoomTagSpec> objects_;
  PoseEstimatorParams params_;
  struct Fix {
    bool seen = false;
    cp::Pose2 body;
    double stamp = 0;
    double margin = 0;
  };
  std::vector<Fix> fixes_;
};

}  // namespace cp::perception
