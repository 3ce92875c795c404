#include "core/path.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace cp {

Path::Path(std::vector<Vec2> points) {
  points_.reserve(points.size());
  for (const Vec2& p : points) {
    if (!isFinite(p)) throw InputError("path: waypoint is not finite");
    if (!points_.empty() && (p - points_.back()).norm() < 1e-9) continue;
    points_.push_back(p);
  }
  cumulative_.resize(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    cumulative_[i] = cumulative_[i - 1] + (points_[i] - points_[i - 1]).norm();
}

std::size_t Path::indexAtOrAfter(double s) const {
  auto it = std::lower_bound(cumulative_.begin(), cumulative_.end(), s);
  if (it == cumulative_.end()) return points_.empty() ? 0 : points_.size() - 1;
  return static_cast<std::size_t>(it - cumulative_.begin());
}

Vec2 Path::pointAt(double s) const {
  if (points_.empty()) return Vec2::Zero();
  if (points_.size() == 1 || s <= 0.0) return points_.front();
  if (s >= length()) return points_.back();
  std::size_t i = indexAtOrAfter(s);  // cumulative_[i] >= s, i >= 1
  if (i == 0) i = 1;
  const double seg = cumulative_[i] - cumulative_[i - 1];
  const double f = seg > 0.0 ? (s - cumulative_[i - 1]) / seg : 0.0;
  return points_[i - 1] + f * (points_[i] - points_[i - 1]);
}

Vec2 Path::tangentAt(double s) const {
  if (points_.size() < 2) return Vec2::UnitX();
  std::size_t i = std::clamp<std::size_t>(indexAtOrAfter(s), 1, points_.size() - 1);
  if (s <= 0.0) i = 1;
  return (points_[i] - points_[i - 1]).normalized();
}

Path Path::resampled(double spacing) const {
  if (!(spacing > 0.0)) throw InputError("path: resampling spacing must be > 0");
  if (points_.size() < 2) return *this;
  const double L = length();
  const auto n = static_cast<std::size_t>(std::ceil(L / spacing));
  std::vector<Vec2> out;
  out.reserve(n + 1);
  // Walk the segments once: O(N + n), not a binary search per sample.
  std::size_t seg = 1;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = L * static_cast<double>(k) / static_cast<double>(n);
    while (seg + 1 < points_.size() && cumulative_[seg] < s) ++seg;
    const double len = cumulative_[seg] - cumulative_[seg - 1];
    const double f = len > 0.0 ? std::clamp((s - cumulative_[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(points_[seg - 1] + f * (points_[seg] - points_[seg - 1]));
  }
  out.push_back(points_.back());
  return Path(std::move(out));
}

namespace {
PathProjection projectOnSegment(const std::vector<Vec2>& pts, const std::vector<double>& cum,
                                std::size_t i, const Vec2& p) {
  PathProjection r;
  r.index = i;
  const Vec2 a = pts[i], ab = pts[i + 1] - pts[i];
  const double len2 = ab.squaredNorm();
  r.fraction = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  r.point = a + r.fraction * ab;
  r.s = cum[i] + r.fraction * (cum[i + 1] - cum[i]);
  r.distance = (p - r.point).norm();
  return r;
}
}  // namespace

PathProjection Path::projectWindow(const Vec2& p, double s_from, double s_to) const {
  PathProjection best;
  if (points_.empty()) return best;
  if (points_.size() == 1) {
    best.point = points_.front();
    best.distance = (p - best.point).norm();
    return best;
  }
  std::size_t lo = indexAtOrAfter(std::max(0.0, s_from));
  if (lo > 0) --lo;
  std::size_t hi = std::min(indexAtOrAfter(s_to), points_.size() - 1);
  if (hi <= lo) hi = std::min(lo + 1, points_.size() - 1);
  if (lo >= hi) lo = hi - 1;
  best.distance = 1e300;
  for (std::size_t i = lo; i < hi; ++i) {
    PathProjection c = projectOnSegment(points_, cumulative_, i, p);
    if (c.distance < best.distance) best = c;
  }
  return best;
}

PathProjection Path::project(const Vec2& p) const { return projectWindow(p, 0.0, length() + 1.0); }

}  // namespace cp
