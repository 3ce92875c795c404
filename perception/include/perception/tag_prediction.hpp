#pragma once
// Where the state estimator expects each tag in the next frame, in pixels:
// the TagTracker's regions of interest. A predicted pose (robot or object) is
// placed on its tag's height plane and projected through the camera model
// (distortion included).
#include <Eigen/Geometry>

#include <optional>

#include "core/geometry.hpp"
#include "perception/camera_model.hpp"
#include "perception/tag_layout.hpp"
#include "perception/tag_tracker.hpp"

namespace cp::perception {

/// A face-up tag of edge `size` (m) centred at `centre` on the plane
/// z = `height` of frame F, turned by `yaw`: its pixel centre and mean edge
/// in px. Nullopt when the tag is behind the camera.
std::optional<TagPrediction> predictTag(int id, const cp::Vec2& centre, double height, double size, double yaw,
                                        const CameraModel& camera, const Eigen::Isometry3d& T_frame_camera);

/// The tag mounted on a body at `body` (the mounting's offset and yaw applied).
std::optional<TagPrediction> predictMountedTag(const TagMount& mount, const cp::Pose2& body, const CameraModel& camera,
                                               const Eigen::Isometry3d& T_frame_camera);

}  // namespace cp::perception
