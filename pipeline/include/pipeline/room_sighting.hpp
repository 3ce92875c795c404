#pragma once
// A room looked at through the overhead camera: each frame is searched
// whole for tags, and perception's RoomTagTracker places every object of the
// room by its own tag (position, yaw, the radius it was given, the age of
// its last fix). The camera's pose over the floor is given, or estimated
// from the anchors of the first frame that shows them. Nothing here knows
// the simulator: `tidy --sensing vision` feeds it rendered frames, a live
// room would feed it the camera's stream.
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/camera_model.hpp"
#include "perception/floor_pose.hpp"
#include "perception/frame_check.hpp"
#include "perception/perception_config.hpp"
#include "perception/room_tags.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/vision_tracker.hpp"

namespace cp::pipeline {

class RoomSighting {
 public:
  /// `objects`: the room's, in its order (each its tag id, the height of its
  /// top where the tag lies, its radius), each tag mounted as
  /// `layout.object` is (size, offset, yaw_offset), of `layout.family`.
  /// `camera`: its intrinsics and, when known, its pose over the floor
  /// (absent: from `layout.anchors` in the first frame that shows them).
  /// `perception`: the scene's (its detector's settings for the
  /// whole-frame search, at full resolution whatever its decimate; its pose
  /// settings for the tag fixes).
  RoomSighting(const perception::TagLayout& layout, std::vector<perception::RoomTagSpec> objects,
               const OverheadCameraSpec& camera, const perception::PerceptionConfig& perception = {});
  ~RoomSighting();

  /// One overhead frame taken at `stamp`. False when it placed nobody: the
  /// frame was refused (size, type), or the floor is not known yet and no
  /// anchors were seen in it.
  bool look(const cv::Mat& frame, double stamp);

  /// Every object of the room, in its order, at `now` (an object whose tag
  /// was never seen is not valid; one not seen lately keeps its last fix,
  /// its age growing).
  std::vector<perception::RoomObjectEstimate> at(double now) const;

  bool floorKnown() const { return floor_.has_value(); }
  const perception::FloorCalibration& floor() const { return *floor_; }
  int framesSeen() const { return frames_; }
  int framesRefused() const { return refused_; }

 private:
  perception::TagLayout layout_;
  perception::CameraModel camera_;
  std::optional<perception::FloorCalibration> floor_;
  perception::TagDetector detector_;
  perception::FrameLimits limits_;
  perception::RoomTagTracker tracker_;
  int frames_ = 0, refused_ = 0;
};

}  // namespace cp::pipeline
