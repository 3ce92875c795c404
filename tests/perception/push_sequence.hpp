#pragma once
// A rendered push for the tracker's tests and bench/perception: the
// simulator's world (the robot driving into a box and pushing it on a curve)
// seen by sim::OverheadRenderer with camera effects, frame by frame at a fixed
// rate, with where each tag truly is in every frame.
#include <opencv2/core.hpp>

#include <memory>
#include <vector>

#include "core/camera_info.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"
#include "sim/camera_effects.hpp"
#include "sim/overhead_renderer.hpp"

namespace cp::perception::test {

struct PushSequenceParams {
  int width = 1280;                 ///< 1280x720 or 1920x1080 (same field of view)
  int frames = 60;
  double fps = 30.0;
  double robot_tag = 0.16;          ///< m
  double object_tag = 0.10;         ///< m
  double camera_height = 3.0;       ///< m
  double speed = 0.35;              ///< m/s, the robot's forward command
  double turn = 0.25;               ///< rad/s
  sim::CameraEffects effects;       ///< e.g. sim::CameraEffects::cheapIpCamera()
  std::uint64_t seed = 3;
  /// Tags drawn on the floor that the layout does not list (false tags).
  std::vector<sim::RenderAnchor> extra_floor_tags;
};

/// Where a tag truly is in one frame (libapriltag's pixel convention).
struct TagTruth {
  int id = -1;
  cp::Vec2 center = cp::Vec2::Zero();
  double size_px = 0.0;
};

struct PushSequence {
  cp::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_world_camera;
  TagLayout layout;                            ///< robot id 0, object id 1, four anchors
  std::vector<cv::Mat> frames;                 ///< BGR
  std::vector<std::vector<TagTruth>> truth;    ///< per frame: robot, object
};

PushSequence renderPushSequence(const PushSequenceParams& p);

/// True when `dets` hold tag `t.id` with its centre within max(2 px, 15 % of
/// its size) of the truth.
bool found(const std::vector<TagDetection>& dets, const TagTruth& t);

}  // namespace cp::perception::test
