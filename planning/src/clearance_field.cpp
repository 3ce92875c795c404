#include "planning/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/errors.hpp"

namespace cp::planning {

namespace {

/// For every pixel, the padded index of the nearest zero pixel of `mask`.
std::vector<std::int32_t> nearestZero(const cv::Mat& mask) {
  cv::Mat dist, labels;
  cv::distanceTransform(mask, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Each zero pixel has its own label; map labels back to their pixels.
  std::vector<std::int32_t> pixel_of_label(static_cast<std::size_t>(mask.total()) + 1, -1);
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<std::uint8_t>(r, c) == 0) pixel_of_label[labels.at<int>(r, c)] = r * mask.cols + c;
  std::vector<std::int32_t> out(mask.total(), -1);
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c) out[static_cast<std::size_t>(r) * mask.cols + c] = pixel_of_label[labels.at<int>(r, c)];
  return out;
}

/// Distance from p to the unit square of cell (ix, iy) (corners at integer
/// padded-cell coordinates: the square spans [ix - 0.5, ix + 0.5] around its
/// centre ix), in cells; `away` gets the unit vector from the square to p.
double distanceToCell(double px, double py, int ix, int iy, cp::Vec2& away) {
  const double qx = std::clamp(px, ix - 0.5, ix + 0.5), qy = std::clamp(py, iy - 0.5, iy + 0.5);
  const double dx = px - qx, dy = py - qy;
  const double d = std::hypot(dx, dy);
  if (d > 0) away = cp::Vec2(dx, dy) / d;
  else away = cp::Vec2(px - ix, py - iy).normalized();
  return d;
}

}  // namespace

ClearanceField::ClearanceField(const cp::OccupancyGrid& grid) : grid_(grid) {
  if (grid.width <= 0 || grid.height <= 0 ||
      grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height)
    throw InputError("clearance field: the occupancy grid is empty or inconsistent");
  if (!(grid.resolution > 0.0)) throw InputError("clearance field: resolution must be > 0");
  stride_ = grid.width + 2;
  rows_ = grid.height + 2;
  // A border of obstacle cells: outside the map is never free.
  cv::Mat free_mask(rows_, stride_, CV_8UC1, cv::Scalar(0));
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
      free_mask.at<std::uint8_t>(cy + 1, cx + 1) = grid.at(cx, cy) == 0 ? 255 : 0;
  const cv::Mat blocked_mask = 255 - free_mask;

  const std::vector<std::int32_t> to_obstacle = nearestZero(free_mask);
  std::vector<std::int32_t> to_free;
  const bool any_free = cv::countNonZero(free_mask) > 0;
  if (any_free) to_free = nearestZero(blocked_mask);
  free_.resize(free_mask.total());
  nearest_.resize(free_mask.total());
  for (std::size_t i = 0; i < free_.size(); ++i) {
    free_[i] = free_mask.data[i] != 0;
    nearest_[i] = free_[i] ? to_obstacle[i] : (any_free ? to_free[i] : -1);
  }
  field_.resize(free_.size());
  float best = 0.0f;
  for (int iy = 0; iy < rows_; ++iy)
    for (int ix = 0; ix < stride_; ++ix) {
      const cp::Vec2 local((ix - 0.5) * grid.resolution, (iy - 0.5) * grid.resolution);
      const float v = static_cast<float>(evaluate(local, nullptr));
      field_[static_cast<std::size_t>(iy) * stride_ + ix] = v;
      best = std::max(best, v);
    }
  max_clearance_ = best;
}

double ClearanceField::evaluate(const cp::Vec2& local, cp::Vec2* direction) const {
  // Padded-cell coordinates: cell (cx, cy) has its centre at (cx + 1, cy + 1).
  const double px = local.x() / grid_.resolution + 0.5, py = local.y() / grid_.resolution + 0.5;
  const double cpx = std::clamp(px, 0.0, stride_ - 1.0), cpy = std::clamp(py, 0.0, rows_ - 1.0);
  const int own_x = std::clamp(static_cast<int>(std::lround(cpx)), 0, stride_ - 1);
  const int own_y = std::clamp(static_cast<int>(std::lround(cpy)), 0, rows_ - 1);
  const bool inside_free = free_[static_cast<std::size_t>(own_y) * stride_ + own_x] != 0 && cpx == px && cpy == py;
  // The four cells whose centres surround the point, and the point's own cell:
  // their nearest cells of the other kind are the candidates.
  const int bx = std::min(static_cast<int>(std::floor(cpx)), stride_ - 2);
  const int by = std::min(static_cast<int>(std::floor(cpy)), rows_ - 2);
  double best = 1e300;
  cp::Vec2 best_dir = cp::Vec2::UnitX();
  for (int k = 0; k < 4; ++k) {
    const int ix = bx + (k & 1), iy = by + (k >> 1);
    const std::size_t idx = static_cast<std::size_t>(iy) * stride_ + ix;
    // A candidate of the other kind: a neighbour of the other kind is one itself.
    std::int32_t target = -1;
    if ((free_[idx] != 0) != inside_free) target = static_cast<std::int32_t>(idx);
    else target = nearest_[idx];
    if (target < 0) continue;
    cp::Vec2 away;
    const double d = distanceToCell(px, py, target % stride_, target / stride_, away);
    if (d < best) best = d, best_dir = away;
  }
  if (best == 1e300) best = 0.0;  // a map without any free cell
  if (direction) *direction = inside_free ? best_dir : -best_dir;
  return (inside_free ? best : -best) * grid_.resolution;
}

double ClearanceField::clearance(const cp::Vec2& world) const {
  if (field_.empty() || !isFinite(world)) return -1.0;
  return evaluate(grid_.origin.transformToLocal(world), nullptr);
}

cp::Vec2 ClearanceField::gradient(const cp::Vec2& world) const {
  if (field_.empty() || !isFinite(world)) return Vec2::Zero();
  cp::Vec2 dir;
  evaluate(grid_.origin.transformToLocal(world), &dir);
  return grid_.origin.rotateToWorld(dir);
}

bool ClearanceField::segmentClear(const cp::Vec2& a, const cp::Vec2& b, double min_clearance) const {
  const double length = (b - a).norm();
  const double floor_step = 0.25 * grid_.resolution;
  if (clearance(b) < min_clearance) return false;
  if (length <= 0.0) return clearance(a) >= min_clearance;
  const Vec2 dir = (b - a) / length;
  for (double t = 0.0; t < length;) {
    const double c = clearance(a + t * dir);
    if (c < min_clearance) return false;
    t += std::max(c - min_clearance, floor_step);
  }
  return true;
}

double ClearanceField::minClearanceOnSegment(const cp::Vec2& a, const cp::Vec2& b) const {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * grid_.resolution))));
  double lowest = clearance(a);
  for (int i = 1; i <= steps; ++i) lowest = std::min(lowest, clearance(a + (b - a) * (double(i) / steps)));
  return lowest;
}

}  // namespace cp::planning
