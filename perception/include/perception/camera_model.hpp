#pragma once
// The pinhole + plumb_bob camera of core/camera_info.hpp as OpenCV matrices,
// with the pixel <-> ray conversions perception needs. Distortion is handled
// here once, so every later step works on ideal (undistorted) geometry.
#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <vector>

#include "core/camera_info.hpp"

namespace cp::perception {

class CameraModel {
 public:
  /// Throws cp::InputError when the intrinsics are unusable (non-positive
  /// focal length or image size, non-finite numbers).
  explicit CameraModel(const cp::CameraIntrinsics& intrinsics);

  const cv::Mat& K() const { return K_; }  ///< 3x3 CV_64F
  const cv::Mat& D() const { return D_; }  ///< 1xN CV_64F (N may be 0)
  const cp::CameraIntrinsics& intrinsics() const { return intr_; }
  bool hasDistortion() const { return intr_.hasDistortion(); }

  /// Distorted (as seen) pixel -> ideal pinhole pixel with the same K.
  /// Iterates to convergence (OpenCV's default 5 iterations are not enough
  /// near the image corners of a wide lens).
  cv::Point2d undistortPixel(const cv::Point2d& distorted) const;
  /// Batch form of undistortPixel.
  std::vector<cv::Point2d> undistortPixels(const std::vector<cv::Point2d>& distorted) const;
  /// Camera-frame points (OpenCV: x right, y down, z forward) -> distorted pixels.
  std::vector<cv::Point2d> project(const std::vector<cv::Point3d>& pts_camera) const;
  /// Unit-free viewing ray (z = 1) in the camera frame through a distorted pixel.
  Eigen::Vector3d rayThroughPixel(const cv::Point2d& distorted) const;

 private:
  cp::CameraIntrinsics intr_;
  cv::Mat K_;
  cv::Mat D_;
};

}  // namespace cp::perception
