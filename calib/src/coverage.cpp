#include "calib/coverage.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace cp::calib {

CoverageGrid::CoverageGrid(cv::Size image_size, const CoverageParams& params)
    : size_(image_size), params_(params) {
  params_.cells_x = std::max(1, params_.cells_x);
  params_.cells_y = std::max(1, params_.cells_y);
  covered_.assign(static_cast<std::size_t>(params_.cells_x * params_.cells_y), 0);
}

int CoverageGrid::cellOf(const cv::Point2f& p) const {
  if (size_.width <= 0 || size_.height <= 0) return -1;
  const int cx = static_cast<int>(std::floor(p.x * params_.cells_x / size_.width));
  const int cy = static_cast<int>(std::floor(p.y * params_.cells_y / size_.height));
  if (cx < 0 || cy < 0 || cx >= params_.cells_x || cy >= params_.cells_y) return -1;
  return cy * params_.cells_x + cx;
}

double CoverageGrid::fraction() const {
  const auto n = std::count(covered_.begin(), covered_.end(), 1);
  return static_cast<double>(n) / static_cast<double>(covered_.size());
}

int CoverageGrid::newCells(const BoardView& view) const {
  std::set<int> fresh;
  for (const auto& p : view.image_points) {
    const int c = cellOf(p);
    if (c >= 0 && !covered_[static_cast<std::size_t>(c)]) fresh.insert(c);
  }
  return static_cast<int>(fresh.size());
}

double CoverageGrid::novelty(const BoardView& a, const BoardView& b) const {
  std::map<int, cv::Point2f> by_id;
  for (std::size_t i = 0; i < b.corner_ids.size(); ++i) by_id[b.corner_ids[i]] = b.image_points[i];
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.corner_ids.size(); ++i) {
    const auto it = by_id.find(a.corner_ids[i]);
    if (it == by_id.end()) continue;
    sum += cv::norm(a.image_points[i] - it->second);
    ++n;
  }
  if (n == 0) return 1.0;
  const double diagonal = std::hypot(size_.width, size_.height);
  return sum / n / diagonal;
}

bool CoverageGrid::addsInformation(const BoardView& view) const {
  if (accepted_.empty()) return true;
  if (newCells(view) >= params_.min_new_cells) return true;
  for (const auto& seen : accepted_)
    if (novelty(view, seen) < params_.min_novelty) return false;
  return true;
}

void CoverageGrid::add(const BoardView& view) {
  for (const auto& p : view.image_points) {
    const int c = cellOf(p);
    if (c >= 0) covered_[static_cast<std::size_t>(c)] = 1;
  }
  accepted_.push_back(view);
}

void CoverageGrid::draw(cv::Mat& bgr) const {
  cv::Mat shade = bgr.clone();
  for (int cy = 0; cy < params_.cells_y; ++cy)
    for (int cx = 0; cx < params_.cells_x; ++cx) {
      const cv::Point tl(cx * bgr.cols / params_.cells_x, cy * bgr.rows / params_.cells_y);
      const cv::Point br((cx + 1) * bgr.cols / params_.cells_x, (cy + 1) * bgr.rows / params_.cells_y);
      const bool on = covered_[static_cast<std::size_t>(cy * params_.cells_x + cx)] != 0;
      cv::rectangle(shade, tl, br, on ? cv::Scalar(0, 160, 0) : cv::Scalar(0, 0, 160), cv::FILLED);
    }
  cv::addWeighted(bgr, 0.75, shade, 0.25, 0.0, bgr);
}

}  // namespace cp::calib
