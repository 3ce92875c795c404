#pragma once
// A polyline path with cumulative arc length, the waypoints Q of the paper.
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"

namespace cp {

/// Where a point projects onto a path: the segment [index, index+1], the
/// fraction along it, the arc length s of the projection and the distance.
struct PathProjection {
  std::size_t index = 0;
  double fraction = 0.0;
  double s = 0.0;
  double distance = 0.0;
  Vec2 point = Vec2::Zero();
};

class Path {
 public:
  Path() = default;
  /// Consecutive duplicate points are dropped; non-finite points throw InputError.
  explicit Path(std::vector<Vec2> points);

  const std::vector<Vec2>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const Vec2& operator[](std::size_t i) const { return points_[i]; }
  const Vec2& front() const { return points_.front(); }
  const Vec2& back() const { return points_.back(); }

  /// Arc length from the first point to point i.
  double arcLength(std::size_t i) const { return cumulative_[i]; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

  /// Point at arc length s (clamped to [0, length]).
  Vec2 pointAt(double s) const;
  /// Unit tangent at arc length s (the direction of the segment it lies on).
  Vec2 tangentAt(double s) const;

  /// The same path with points every `spacing` metres (ends kept exactly).
  Path resampled(double spacing) const;

  /// Closest point over the whole path, O(N).
  PathProjection project(const Vec2& p) const;
  /// Closest point among segments whose arc length lies in [s_from, s_to];
  /// O(window) — what a control loop uses with the previous projection.
  PathProjection projectWindow(const Vec2& p, double s_from, double s_to) const;

  /// Index of the first point with arc length >= s.
  std::size_t indexAtOrAfter(double s) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;
};

}  // namespace cp
