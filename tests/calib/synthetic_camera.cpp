#include "synthetic_camera.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace cp::calib::test {

namespace {
cv::Mat Kmat(const CameraIntrinsics& c) { return cv::Mat(3, 3, CV_64F, const_cast<double*>(c.K.data())).clone(); }
cv::Mat Dmat(const CameraIntrinsics& c) {
  return cv::Mat(1, static_cast<int>(c.D.size()), CV_64F, const_cast<double*>(c.D.data())).clone();
}
}  // namespace

SyntheticCamera::SyntheticCamera(const CameraIntrinsics& camera, int supersample)
    : camera_(camera), supersample_(std::max(1, supersample)) {
  // Exact undistortion on the pixel grid (one pixel beyond each border), then
  // bilinear interpolation for the sub-pixels: the undistortion map is so
  // smooth at the scale of a pixel (curvature ~1e-4 px per px^2 on the test
  // lenses) that interpolation errs by ~1e-5 px, and it is 9x cheaper than
  // undistorting every sub-pixel ray.
  const int gw = camera.width + 2, gh = camera.height + 2;
  std::vector<cv::Point2d> grid_px;
  grid_px.reserve(static_cast<std::size_t>(gw) * gh);
  for (int v = -1; v <= camera.height; ++v)
    for (int u = -1; u <= camera.width; ++u) grid_px.emplace_back(u, v);
  // 20 fixed-point iterations: the default five leave errors of tenths of a
  // pixel in the corners of a strongly distorted image, which would bias the
  // ground truth; 20 round-trip to 1e-12 px on the test cameras. (An EPS
  // criterion would reproject every point each iteration: 4x slower.)
  std::vector<cv::Point2d> grid;
  cv::undistortPoints(grid_px, grid, Kmat(camera), Dmat(camera), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT, 20, 0.0));
  const int s = supersample_;
  rays_.reserve(static_cast<std::size_t>(camera.width) * camera.height * s * s);
  for (int v = 0; v < camera.height * s; ++v)
    for (int u = 0; u < camera.width * s; ++u) {
      const double x = (u + 0.5) / s - 0.5, y = (v + 0.5) / s - 0.5;  // sub-pixel centre, OpenCV pixels
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      const double fx = x - x0, fy = y - y0;
      auto at = [&](int gx, int gy) { return grid[static_cast<std::size_t>((gy + 1) * gw + (gx + 1))]; };
      rays_.push_back((1 - fx) * (1 - fy) * at(x0, y0) + fx * (1 - fy) * at(x0 + 1, y0) +
                      (1 - fx) * fy * at(x0, y0 + 1) + fx * fy * at(x0 + 1, y0 + 1));
    }
}

cv::Point2d SyntheticCamera::project(const Eigen::Vector3d& p) const {
  std::vector<cv::Point3d> pts{{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), Kmat(camera_), Dmat(camera_), out);
  return out[0];
}

cv::Mat SyntheticCamera::render(const Eigen::Isometry3d& T_camera_plane, const Albedo& albedo,
                                const RenderOptions& opt) const {
  Eigen::Matrix3d M;
  M.col(0) = T_camera_plane.linear().col(0);
  M.col(1) = T_camera_plane.linear().col(1);
  M.col(2) = T_camera_plane.translation();
  const Eigen::Matrix3d Minv = M.inverse();
  const int s = supersample_;
  cv::Mat out(camera_.height, camera_.width, CV_64F, cv::Scalar(0));
  const double weight = 1.0 / (s * s);
  std::size_t k = 0;
  for (int v = 0; v < camera_.height * s; ++v) {
    double* row = out.ptr<double>(v / s);
    for (int u = 0; u < camera_.width * s; ++u, ++k) {
      const Eigen::Vector3d q = Minv * Eigen::Vector3d(rays_[k].x, rays_[k].y, 1.0);
      // q = (X, Y, 1) / depth: the plane is in front of the camera when q.z > 0.
      const double g = q.z() > 1e-12 ? albedo(q.x() / q.z(), q.y() / q.z()) : opt.background;
      row[u / s] += weight * g;
    }
  }
  if (opt.blur_sigma_px > 0.0) cv::GaussianBlur(out, out, cv::Size(0, 0), opt.blur_sigma_px);
  if (opt.noise_sigma > 0.0) {
    cv::Mat noise(out.size(), CV_64F);
    cv::RNG rng(opt.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, opt.noise_sigma);
    out += noise;
  }
  cv::Mat gray;
  out.convertTo(gray, CV_8U);  // saturates
  return gray;
}

Albedo chessboardAlbedo(int cols, int rows, double square) {
  return [=](double x, double y) {
    const double white = 235.0, black = 20.0, beyond = 90.0;
    if (x < -2 * square || y < -2 * square || x > (cols + 1) * square || y > (rows + 1) * square) return beyond;
    if (x < -square || y < -square || x > cols * square || y > rows * square) return white;
    const int i = static_cast<int>(std::floor(x / square)) + 1;
    const int j = static_cast<int>(std::floor(y / square)) + 1;
    return ((i + j) % 2 == 0) ? black : white;
  };
}

Albedo imageAlbedo(const cv::Mat& gray, double ppm, double margin) {
  const cv::Mat img = gray.clone();
  return [img, ppm, margin](double x, double y) {
    const double w = img.cols / ppm, h = img.rows / ppm;
    if (x < -margin || y < -margin || x > w + margin || y > h + margin) return 90.0;
    const int u = static_cast<int>(std::floor(x * ppm));
    const int v = static_cast<int>(std::floor(y * ppm));
    if (u < 0 || v < 0 || u >= img.cols || v >= img.rows) return 235.0;
    // Map the drawing's 0..255 onto paper contrast (ink is never perfectly black).
    return 20.0 + img.at<unsigned char>(v, u) * (215.0 / 255.0);
  };
}

Eigen::Isometry3d poseLookingAt(const CameraIntrinsics& c, const Eigen::Vector3d& centre, double u, double v,
                                double depth, double roll, double pitch, double yaw) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d ray((u - c.cx()) / c.fx(), (v - c.cy()) / c.fy(), 1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = depth * ray - R * centre;
  return T;
}

}  // namespace cp::calib::test
