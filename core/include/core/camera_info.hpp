#pragma once
// Pinhole camera intrinsics with plumb_bob (OpenCV) distortion, as in the ROS
// camera_info YAML. Shared by perception (to undistort) and sim (to render),
// so both use the same model.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace cp {

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  std::string name = "camera";
  /// Row-major 3x3: fx 0 cx / 0 fy cy / 0 0 1.
  std::array<double, 9> K{0, 0, 0, 0, 0, 0, 0, 0, 1};
  std::string distortion_model = "plumb_bob";
  /// k1 k2 p1 p2 k3 (plumb_bob); empty or zeros means no distortion.
  std::vector<double> D;

  double fx() const { return K[0]; }
  double fy() const { return K[4]; }
  double cx() const { return K[2]; }
  double cy() const { return K[5]; }
  bool hasDistortion() const;

  /// An ideal camera with a horizontal field of view `hfov_rad`.
  static CameraIntrinsics fromFov(int width, int height, double hfov_rad);
};

/// Reads ROS camera_info YAML, or OpenCV FileStorage YAML with camera_matrix /
/// distortion_coefficients (!!opencv-matrix) and image_width/height. Throws
/// InputError naming the file and key.
CameraIntrinsics loadCameraIntrinsics(const std::filesystem::path& file);

/// Writes ROS camera_info YAML (rectification identity, projection = [K|0]).
/// Writes to a temporary file and renames, so no file is ever half-written.
void saveCameraIntrinsics(const CameraIntrinsics& cam, const std::filesystem::path& file);

}  // namespace cp
