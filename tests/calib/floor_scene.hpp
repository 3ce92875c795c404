#pragma once
// Test-only floor scene: AprilTags lying on the floor, rendered through a
// known overhead camera (with distortion) by warping libapriltag's bitmaps
// with the exact camera model. The tag geometry follows docs/formats.md ("Tag mounting"),
// derived here independently of perception: a tag lying face up with yaw 0
// has its top edge towards world +x and its right edge towards world -y.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <vector>

#include "perception/tag_layout.hpp"
#include "synthetic_camera.hpp"

namespace cp::calib::test {

struct FloorTag {
  int id;
  double size;  // black border edge, metres
  double x, y, yaw;
};

/// 960x720, fx 560, fy 558, cx 482, cy 356, k1 -0.12, k2 0.03, p1 5e-4, p2 -3e-4.
const CameraIntrinsics& floorCamera();
const SyntheticCamera& floorRenderer();
/// The true camera pose: tilted 12 degrees, yawed 20, its optical axis meeting
/// the floor at (2.0, 1.5) 2.8 m away.
Eigen::Isometry3d trueWorldCamera();
/// Five anchors spread over the view, plus tag 5 (not an anchor) at (1.3, 0.9).
std::vector<FloorTag> floorTags();
/// The scene's layout: family tag36h11, robot 0, object 1, the five anchors.
perception::TagLayout floorLayout();
/// Renders the tags on a grey floor seen from T_world_camera.
cv::Mat renderFloor(const std::vector<FloorTag>& tags, const Eigen::Isometry3d& T_world_camera, unsigned seed);

}  // namespace cp::calib::test
