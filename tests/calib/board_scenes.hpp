#pragma once
// Shared ground truth for the intrinsics tests: one distorted camera and a
// fixed set of board poses spread over the image at several tilts.
#include <vector>

#include "calib/board.hpp"
#include "synthetic_camera.hpp"

namespace cp::calib::test {

/// 640x480, fx 610, fy 606, cx 326, cy 237, k1 -0.22, k2 0.06, p1 8e-4, p2 -6e-4.
const CameraIntrinsics& trueCamera();
/// The renderer for trueCamera() (built once: the ray table is costly).
const SyntheticCamera& trueRenderer();

/// Board poses whose corners all land inside the image with a margin.
/// `spread` false keeps every view near the image centre (poor coverage).
std::vector<Eigen::Isometry3d> boardPoses(const BoardSpec& spec, bool spread = true);

/// Renders `spec` (chessboard or ChArUco) at `T_camera_board`.
cv::Mat renderBoard(const BoardSpec& spec, const Eigen::Isometry3d& T_camera_board, unsigned seed);

}  // namespace cp::calib::test
