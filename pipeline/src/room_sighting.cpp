#include "pipeline/room_sighting.hpp"

#include <spdlog/spdlog.h>

namespace cp::pipeline {

namespace {
// The scene's detector at full resolution: the room's tags are small in a
// whole-room view, and at the default decimation of 2 a tag whose white ring
// meets a dark edge was lost (data/objects.yaml's heavy_box, 0.16 m tag on
// its 0.24 m top, 1.2 m off the nadir of a camera 4 m up: missed at 2,
// found at 1, tests/pipeline/test_room_sighting.cpp). A look is one frame
// before a plan, not one per tick: the cost is paid once.
perception::DetectorParams detectorOf(const perception::PerceptionConfig& p, const perception::TagLayout& layout) {
  perception::DetectorParams d = p.detector;
  d.family = layout.family;
  d.decimate = 1.0f;
  return d;
}
}  // namespace

RoomSighting::RoomSighting(const perception::TagLayout& layout, std::vector<perception::RoomTagSpec> objects,
                           const OverheadCameraSpec& camera, const perception::PerceptionConfig& perception)
    : layout_(layout),
      camera_(camera.intrinsics),
      floor_(camera.floor),
      detector_(detectorOf(perception, layout)),
      limits_(perception::FrameLimits::forDecimation(1.0).withCamera(camera.intrinsics)),
      tracker_(layout, std::move(objects), perception.pose) {}

RoomSighting::~RoomSighting() = default;

bool RoomSighting::look(const cv::Mat& frame, double stamp) {
  // libapriltag must never see a frame it cannot take (a few rows high
  // crashes it): such a frame is counted and the estimates just age.
  if (const auto why = perception::checkFrame(frame, limits_)) {
    if (refused_++ % 100 == 0) spdlog::warn("room: frame refused ({}): {} so far", *why, refused_);
    return false;
  }
  ++frames_;
  const std::vector<perception::TagDetection> detections = detector_.detect(frame);
  if (!floor_) {
    try {
      floor_ = perception::estimateFloorFromAnchors(detections, layout_, camera_);
      spdlog::info("room: camera pose over the floor from {} anchors, reprojection {:.2f} px",
                   floor_->anchor_ids.size(), floor_->reprojection_error_px);
    } catch (const std::exception& e) {
      spdlog::debug("room: no floor yet: {}", e.what());
      return false;
    }
  }
  tracker_.addFrame(detections, camera_, floor_->T_world_camera, stamp);
  return true;
}

std::vector<perception::RoomObjectEstimate> RoomSighting::at(double now) const { return tracker_.at(now); }

}  // namespace cp::pipeline
