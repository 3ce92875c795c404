#include "perception/camera_model.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

#include "core/errors.hpp"

namespace cp::perception {
namespace {
// Convergence of the iterative undistortion: far below the detector's
// sub-pixel noise, cheap for the handful of corners per frame.
const cv::TermCriteria kUndistortCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-12);
}  // namespace

CameraModel::CameraModel(const cp::CameraIntrinsics& intrinsics) : intr_(intrinsics) {
  for (double v : intr_.K)
    if (!std::isfinite(v)) throw InputError("camera '" + intr_.name + "': camera matrix has a non-finite number");
  for (double v : intr_.D)
    if (!std::isfinite(v)) throw InputError("camera '" + intr_.name + "': distortion has a non-finite number");
  if (!(intr_.fx() > 0) || !(intr_.fy() > 0))
    throw InputError("camera '" + intr_.name + "': focal lengths must be > 0");
  if (intr_.width <= 0 || intr_.height <= 0)
    throw InputError("camera '" + intr_.name + "': image size must be > 0");
  K_ = cv::Mat(3, 3, CV_64F);
  for (int i = 0; i < 9; ++i) K_.at<double>(i / 3, i % 3) = intr_.K[static_cast<std::size_t>(i)];
  if (intr_.hasDistortion()) {
    D_ = cv::Mat(1, static_cast<int>(intr_.D.size()), CV_64F);
    for (std::size_t i = 0; i < intr_.D.size(); ++i) D_.at<double>(0, static_cast<int>(i)) = intr_.D[i];
  } else {
    D_ = cv::Mat(1, 0, CV_64F);
  }
}

std::vector<cv::Point2d> CameraModel::undistortPixels(const std::vector<cv::Point2d>& distorted) const {
  if (distorted.empty() || D_.empty()) return distorted;
  std::vector<cv::Point2d> ideal;
  cv::undistortPoints(distorted, ideal, K_, D_, cv::noArray(), K_, kUndistortCriteria);
  return ideal;
}

cv::Point2d CameraModel::undistortPixel(const cv::Point2d& distorted) const {
  return undistortPixels({distorted}).front();
}

std::vector<cv::Point2d> CameraModel::project(const std::vector<cv::Point3d>& pts_camera) const {
  std::vector<cv::Point2d> px;
  if (pts_camera.empty()) return px;
  const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
  cv::projectPoints(pts_camera, zero, zero, K_, D_, px);
  return px;
}

Eigen::Vector3d CameraModel::rayThroughPixel(const cv::Point2d& distorted) const {
  const cv::Point2d p = undistortPixel(distorted);
  return {(p.x - intr_.cx()) / intr_.fx(), (p.y - intr_.cy()) / intr_.fy(), 1.0};
}

}  // namespace cp::perception
