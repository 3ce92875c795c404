#include "planning/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/errors.hpp"

namespace cp::planning {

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
  cv::Mat blocked_mask = 255 - free_mask;

  // Distance (in cells, centre to centre) to the nearest zero pixel: for free
  // cells the nearest obstacle, for obstacle cells the nearest free cell.
  cv::Mat to_obstacle, to_free;
  cv::distanceTransform(free_mask, to_obstacle, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(blocked_mask, to_free, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);

  const float res = static_cast<float>(grid.resolution);
  field_.resize(static_cast<std::size_t>(rows_) * stride_);
  float best = 0.0f;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < stride_; ++c) {
      const bool is_free = free_mask.at<std::uint8_t>(r, c) != 0;
      const float v = is_free ? (to_obstacle.at<float>(r, c) - 0.5f) * res
                              : -(to_free.at<float>(r, c) - 0.5f) * res;
      field_[static_cast<std::size_t>(r) * stride_ + c] = v;
      best = std::max(best, v);
    }
  max_clearance_ = best;
}

void ClearanceField::toField(const cp::Vec2& world, double& fx, double& fy) const {
  const Vec2 local = grid_.origin.transformToLocal(world) / grid_.resolution;
  // Cell (cx, cy) has its centre at local (cx + 0.5, cy + 0.5) and sits at
  // field index (cx + 1, cy + 1).
  fx = local.x() + 0.5;
  fy = local.y() + 0.5;
}

double ClearanceField::sample(int ix, int iy) const {
  ix = std::clamp(ix, 0, stride_ - 1);
  iy = std::clamp(iy, 0, rows_ - 1);
  return field_[static_cast<std::size_t>(iy) * stride_ + ix];
}

double ClearanceField::clearance(const cp::Vec2& world) const {
  if (field_.empty() || !isFinite(world)) return -1.0;
  double fx = 0, fy = 0;
  toField(world, fx, fy);
  // Beyond the padded field: the border value minus the distance outside.
  const double cfx = std::clamp(fx, 0.0, stride_ - 1.0), cfy = std::clamp(fy, 0.0, rows_ - 1.0);
  const double outside = std::hypot(fx - cfx, fy - cfy) * grid_.resolution;
  const int ix = std::min(static_cast<int>(cfx), stride_ - 2);
  const int iy = std::min(static_cast<int>(cfy), rows_ - 2);
  const double tx = cfx - ix, ty = cfy - iy;
  const double v00 = sample(ix, iy), v10 = sample(ix + 1, iy);
  const double v01 = sample(ix, iy + 1), v11 = sample(ix + 1, iy + 1);
  const double v = (1 - ty) * ((1 - tx) * v00 + tx * v10) + ty * ((1 - tx) * v01 + tx * v11);
  return v - outside;
}

cp::Vec2 ClearanceField::gradient(const cp::Vec2& world) const {
  if (field_.empty() || !isFinite(world)) return Vec2::Zero();
  double fx = 0, fy = 0;
  toField(world, fx, fy);
  const double cfx = std::clamp(fx, 0.0, stride_ - 1.0), cfy = std::clamp(fy, 0.0, rows_ - 1.0);
  Vec2 local_grad;
  if (cfx != fx || cfy != fy) {
    // Outside the map: back towards it.
    local_grad = Vec2(cfx - fx, cfy - fy).normalized();
  } else {
    const int ix = std::min(static_cast<int>(cfx), stride_ - 2);
    const int iy = std::min(static_cast<int>(cfy), rows_ - 2);
    const double tx = cfx - ix, ty = cfy - iy;
    const double v00 = sample(ix, iy), v10 = sample(ix + 1, iy);
    const double v01 = sample(ix, iy + 1), v11 = sample(ix + 1, iy + 1);
    // Derivatives of the bilinear patch, per cell, then per metre.
    const double dx = (1 - ty) * (v10 - v00) + ty * (v11 - v01);
    const double dy = (1 - tx) * (v01 - v00) + tx * (v11 - v10);
    local_grad = Vec2(dx, dy) / grid_.resolution;
  }
  return grid_.origin.rotateToWorld(local_grad);
}

}  // namespace cp::planning

namespace cp::planning {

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
