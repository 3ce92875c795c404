#include "perception/mover_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "perception/robot_silhouette.hpp"

namespace cp::perception {

namespace {

/// Where the ray through `pixel` meets the floor (z = 0), if it goes down.
std::optional<Vec2> floorPoint(const CameraModel& camera, const Eigen::Isometry3d& T_wc, const cv::Point2d& pixel) {
  const Eigen::Vector3d d = T_wc.linear() * camera.rayThroughPixel(pixel);
  const Eigen::Vector3d c = T_wc.translation();
  if (!(d.z() < -1e-9)) return std::nullopt;
  const double t = -c.z() / d.z();
  return Vec2(c.x() + t * d.x(), c.y() + t * d.y());
}

}  // namespace

MoverDetector::MoverDetector(const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                             const MoverVisionParams& params)
    : params_(params), centre_(T_world_camera.translation()) {
  if (!(centre_.z() > 0.0)) throw InputError("movers: the overhead camera must be above the floor");
  const CameraIntrinsics& in = camera.intrinsics();
  image_size_ = cv::Size(in.width, in.height);
  // The raster covers what the image shows of the floor (its border's rays),
  // at most `range` from the nadir.
  const Vec2 nadir(centre_.x(), centre_.y());
  Vec2 lo = nadir + Vec2(params.range, params.range), hi = nadir - Vec2(params.range, params.range);
  const int step = 8;
  auto extend = [&](double u, double v) {
    if (const auto p = floorPoint(camera, T_world_camera, {u, v})) lo = lo.cwiseMin(*p), hi = hi.cwiseMax(*p);
  };
  for (int u = 0; u <= in.width; u += step) extend(u, 0), extend(u, in.height - 1);
  for (int v = 0; v <= in.height; v += step) extend(0, v), extend(in.width - 1, v);
  lo = lo.cwiseMax(nadir - Vec2(params.range, params.range));
  hi = hi.cwiseMin(nadir + Vec2(params.range, params.range));
  if (!(hi.x() > lo.x() && hi.y() > lo.y())) throw InputError("movers: the overhead camera does not see the floor");
  origin_ = lo;
  const int cols = static_cast<int>(std::ceil((hi.x() - lo.x()) / params.cell));
  const int rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / params.cell));
  std::vector<cv::Point3d> pts;
  pts.reserve(static_cast<std::size_t>(rows) * cols);
  const Eigen::Isometry3d T_cw = T_world_camera.inverse();
  std::vector<bool> in_front(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Vec2 w = cellCentre(r, c);
      const Eigen::Vector3d pc = T_cw * Eigen::Vector3d(w.x(), w.y(), 0.0);
      in_front[static_cast<std::size_t>(r) * cols + c] = pc.z() > 0.05;
      pts.emplace_back(pc.x(), pc.y(), std::max(pc.z(), 0.05));
    }
  const std::vector<cv::Point2d> px = camera.project(pts);
  map_x_.create(rows, cols, CV_32F);
  map_y_.create(rows, cols, CV_32F);
  valid_ = cv::Mat::zeros(rows, cols, CV_8U);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      const cv::Point2d p = px[i];
      const bool ok = in_front[i] && p.x >= 0.0 && p.y >= 0.0 && p.x <= in.width - 1.0 && p.y <= in.height - 1.0;
      map_x_.at<float>(r, c) = ok ? static_cast<float>(p.x) : -1.0f;
      map_y_.at<float>(r, c) = ok ? static_cast<float>(p.y) : -1.0f;
      if (ok) valid_.at<std::uint8_t>(r, c) = 255;
    }
}

Vec2 MoverDetector::cellCentre(int row, int col) const {
  return origin_ + params_.cell * Vec2(col + 0.5, row + 0.5);
}

cv::Mat MoverDetector::warp(const cv::Mat& frame) const {
  if (frame.size() != image_size_ || frame.type() != CV_8UC3)
    throw InputError("movers: the frame must be 8-bit BGR of the camera's size");
  cv::Mat out;
  cv::remap(frame, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

void MoverDetector::setBackground(const cv::Mat& frame) {
  background_ = warp(frame);
  learned_ = valid_.clone();
}

void MoverDetector::maskOut(cv::Mat& mask, const std::vector<KnownBody>& known) const {
  // Each body from the floor to its top as the camera sees it: discs scaled
  // about the nadir, their union the silhouette.
  const double cell = params_.cell;
  for (const KnownBody& b : known) {
    RobotSilhouette s{true, b.centre, b.radius, b.height};
    for (const PlaneDisc& d : robotSilhouetteInPlane(s, centre_, 0.0, 0.0, params_.mask_margin)) {
      const Vec2 c = (d.centre - origin_) / cell;
      cv::circle(mask, cv::Point(static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))),
                 static_cast<int>(std::ceil(d.radius / cell)), cv::Scalar(0), cv::FILLED);
    }
  }
}

void MoverDetector::learn(const cv::Mat& frame, double stamp, const std::vector<KnownBody>& known) {
  const cv::Mat now = warp(frame);
  cv::Mat free = valid_.clone();
  maskOut(free, known);
  if (background_.empty()) {
    background_ = cv::Mat::zeros(now.size(), now.type());
    learned_ = cv::Mat::zeros(now.size(), CV_8U);
  }
  const bool step = stamp - last_learn_ >= params_.learn_period;
  if (step) last_learn_ = stamp;
  for (int r = 0; r < background_.rows; ++r) {
    const std::uint8_t* ok = free.ptr<std::uint8_t>(r);
    std::uint8_t* have = learned_.ptr<std::uint8_t>(r);
    cv::Vec3b* b = background_.ptr<cv::Vec3b>(r);
    const cv::Vec3b* f = now.ptr<cv::Vec3b>(r);
    for (int c = 0; c < background_.cols; ++c) {
      if (!ok[c]) continue;
      if (!have[c]) {
        b[c] = f[c];
        have[c] = 255;
      } else if (step) {
        for (int k = 0; k < 3; ++k) b[c][k] = static_cast<std::uint8_t>(b[c][k] + (f[c][k] > b[c][k]) - (f[c][k] < b[c][k]));
      }
    }
  }
}

std::vector<MoverBlob> MoverDetector::detect(const cv::Mat& frame, const std::vector<KnownBody>& known) const {
  std::vector<MoverBlob> out;
  if (background_.empty()) return out;
  const cv::Mat now = warp(frame);
  const int rows = now.rows, cols = now.cols;
  cv::Mat mask = cv::Mat::zeros(rows, cols, CV_8U);
  const double thr = params_.threshold;
  for (int r = 0; r < rows; ++r) {
    const cv::Vec3b* f = now.ptr<cv::Vec3b>(r);
    const cv::Vec3b* b = background_.ptr<cv::Vec3b>(r);
    const std::uint8_t* v = valid_.ptr<std::uint8_t>(r);
    const std::uint8_t* have = learned_.ptr<std::uint8_t>(r);
    std::uint8_t* m = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < cols; ++c) {
      if (!v[c] || !have[c]) continue;
      int diff = 0;
      for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(int(f[c][k]) - int(b[c][k])));
      if (diff <= thr) continue;
      // A shadow darkens the floor by the same ratio in every channel.
      double ratio[3], mean = 0.0;
      for (int k = 0; k < 3; ++k) mean += (ratio[k] = (f[c][k] + 1.0) / (b[c][k] + 1.0)) / 3.0;
      const double spread = std::max({std::abs(ratio[0] - mean), std::abs(ratio[1] - mean), std::abs(ratio[2] - mean)});
      if (mean >= params_.shadow_min && mean <= params_.shadow_max && spread <= params_.shadow_chroma) continue;
      m[c] = 255;
    }
  }
  maskOut(mask, known);
  const double cell = params_.cell;
  const int k = static_cast<int>(params_.open_cells);
  if (k > 0) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * k + 1, 2 * k + 1)));
  last_mask_ = mask;

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const Vec2 nadir(centre_.x(), centre_.y());
  struct Acc {
    double ref = 0.0, lo = 1e9, hi = -1e9, near = 1e9;
    Vec2 sum = Vec2::Zero();
    int cells = 0;
    bool holds_nadir = false;
  };
  std::vector<Acc> acc(static_cast<std::size_t>(std::max(0, n)));
  for (int i = 1; i < n; ++i) {
    const Vec2 c = origin_ + cell * Vec2(centroids.at<double>(i, 0) + 0.5, centroids.at<double>(i, 1) + 0.5);
    acc[i].ref = std::atan2(c.y() - nadir.y(), c.x() - nadir.x());
  }
  // The angular extent seen from the nadir (each cell's own half-width included).
  for (int r = 0; r < rows; ++r) {
    const int* l = labels.ptr<int>(r);
    for (int c = 0; c < cols; ++c) {
      if (l[c] <= 0) continue;
      Acc& a = acc[l[c]];
      const Vec2 q = cellCentre(r, c) - nadir;
      const double dist = q.norm();
      ++a.cells;
      a.sum += q;
      if (dist < cell) {
        a.holds_nadir = true;
        continue;
      }
      const double delta = wrapAngle(std::atan2(q.y(), q.x()) - a.ref);
      const double half = std::atan2(0.5 * cell, dist);
      a.lo = std::min(a.lo, delta - half);
      a.hi = std::max(a.hi, delta + half);
    }
  }
  for (int i = 1; i < n; ++i) {
    Acc& a = acc[i];
    const double area = a.cells * cell * cell;
    if (area < params_.min_area || a.cells == 0) continue;
    MoverBlob b;
    b.area = area;
    const double mid = a.ref + 0.5 * (a.lo + a.hi);
    b.bearing = Vec2(std::cos(mid), std::sin(mid));
    b.sin_half_angle = std::sin(std::min(0.5 * (a.hi - a.lo), 0.5 * kPi));
    a.near = 1e9;
    for (int r = stats.at<int>(i, cv::CC_STAT_TOP); r < stats.at<int>(i, cv::CC_STAT_TOP) + stats.at<int>(i, cv::CC_STAT_HEIGHT); ++r) {
      const int* l = labels.ptr<int>(r);
      for (int c = stats.at<int>(i, cv::CC_STAT_LEFT); c < stats.at<int>(i, cv::CC_STAT_LEFT) + stats.at<int>(i, cv::CC_STAT_WIDTH); ++c)
        if (l[c] == i) a.near = std::min(a.near, (cellCentre(r, c) - nadir).dot(b.bearing) - 0.5 * cell);
    }
    b.near = a.near;
    b.under_camera = a.holds_nadir || b.near <= 2.0 * cell || b.sin_half_angle > 0.9;
    if (b.under_camera) {
      // Seen from above: the floor raster shows the top enlarged about the
      // nadir by H / (H - top).
      const double shrink = std::max(0.0, centre_.z() - params_.top_height) / centre_.z();
      b.position = nadir + shrink * a.sum / a.cells;
      b.radius = std::clamp(shrink * std::sqrt(area / kPi), params_.min_radius, params_.max_radius);
    } else if (const auto disc = moverDisc(b, centre_, std::nullopt, params_)) {
      b.position = disc->first;
      b.radius = disc->second;
    }
    out.push_back(b);
  }
  return out;
}

std::optional<std::pair<Vec2, double>> moverDisc(const MoverBlob& blob, const Eigen::Vector3d& camera,
                                                 const std::optional<Vec2>& heading, const MoverVisionParams& params) {
  if (blob.under_camera) return std::make_pair(blob.position, blob.radius);
  // Half-depth along the bearing and half-width across it, per unit radius:
  // the shape's support in those directions (an ellipse wide across the heading).
  double along = 1.0, across = 1.0;
  if (heading && heading->norm() > 1e-9) {
    const Vec2 h = heading->normalized();
    const double c = std::abs(h.dot(blob.bearing));  // the heading along the bearing
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double q = params.depth_share;
    along = std::sqrt(q * q * c * c + s * s);
    across = std::sqrt(q * q * s * s + c * c);
  }
  const double sn = blob.sin_half_angle;
  const double denominator = across - sn * along;
  double radius = denominator > 1e-6 ? sn * blob.near / denominator : params.max_radius;
  radius = std::clamp(radius, params.min_radius, params.max_radius);
  const Vec2 nadir(camera.x(), camera.y());
  return std::make_pair(Vec2(nadir + (blob.near + radius * along) * blob.bearing), radius);
}

}  // namespace cp::perception
