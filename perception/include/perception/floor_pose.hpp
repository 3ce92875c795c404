#pragma once
// The camera's pose over the floor: read/written as floor.yaml
// (docs/formats.md), or estimated from anchor tags of known world pose.
#include <Eigen/Geometry>

#include <filesystem>
#include <vector>

#include "perception/camera_model.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::perception {

struct FloorCalibration {
  /// Maps camera coordinates (OpenCV: x right, y down, z forward) to world.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// RMS distance (pixels) between detected anchor corners and the corners
  /// reprojected through T_world_camera (with lens distortion).
  double reprojection_error_px = 0;
  std::vector<int> anchor_ids;
};

/// Reads floor.yaml: `T_world_camera: {data: [16 numbers, row-major]}` (a
/// bare 16-number list is accepted too), `reprojection_error_px`,
/// `anchor_ids`. Throws cp::InputError naming the file and key on a missing
/// file, a bad matrix (not 16 finite numbers, last row not 0 0 0 1, rotation
/// not orthonormal).
FloorCalibration loadFloorCalibration(const std::filesystem::path& file);

/// Writes floor.yaml through a temporary file and a rename, so a reader never
/// sees a half-written file. Throws cp::InputError when it cannot write.
void saveFloorCalibration(const FloorCalibration& calib, const std::filesystem::path& file);

/// Camera pose from the anchors among `detections` (ids and family of
/// `layout`): a joint PnP over all anchor corners (planar IPPE start, then
/// Levenberg-Marquardt). Throws cp::InputError when no anchor is in view.
FloorCalibration estimateFloorFromAnchors(const std::vector<TagDetection>& detections, const TagLayout& layout,
                                          const CameraModel& camera);

/// T_world_tag of an anchor lying face up on the floor.
Eigen::Isometry3d anchorPose(const AnchorTag& anchor);

}  // namespace cp::perception
