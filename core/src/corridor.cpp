#include "core/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace cp {

double inflexibility(double width, double robot_radius, double object_radius) {
  const double z = width / (4.0 * (robot_radius + object_radius));
  return z <= 1.0 ? z : 1.0;
}

namespace {
void validate(const Path& path, double width, double rr, double ro) {
  if (path.empty()) throw InputError("corridor: the path has no waypoints");
  if (!(width > 0.0) || !std::isfinite(width))
    throw InputError("corridor: width must be > 0 (got " + std::to_string(width) + ")");
  if (!(rr > 0.0) || !std::isfinite(rr))
    throw InputError("corridor: robot radius must be > 0 (got " + std::to_string(rr) + ")");
  if (!(ro > 0.0) || !std::isfinite(ro))
    throw InputError("corridor: object radius must be > 0 (got " + std::to_string(ro) + ")");
}
}  // namespace

Corridor::Corridor(Path path, double width, double robot_radius, double object_radius)
    : path_(std::move(path)), width_(width), robot_radius_(robot_radius), object_radius_(object_radius) {
  validate(path_, width_, robot_radius_, object_radius_);
}

Corridor::Corridor(Path path, std::vector<double> widths, double robot_radius, double object_radius)
    : path_(std::move(path)), widths_(std::move(widths)), robot_radius_(robot_radius),
      object_radius_(object_radius) {
  if (widths_.size() != path_.size())
    throw InputError("corridor: " + std::to_string(widths_.size()) + " widths for " +
                     std::to_string(path_.size()) + " waypoints");
  width_ = widths_.empty() ? 0.0 : *std::min_element(widths_.begin(), widths_.end());
  for (double w : widths_) validate(path_, w, robot_radius_, object_radius_);
}

double Corridor::widthAtArc(double s) const {
  if (widths_.empty()) return width_;
  const std::size_t i = path_.indexAtOrAfter(s);
  if (i == 0) return widths_.front();
  const double s0 = path_.arcLength(i - 1), s1 = path_.arcLength(i);
  const double f = s1 > s0 ? std::clamp((s - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
  return widths_[i - 1] + f * (widths_[i] - widths_[i - 1]);
}

Corridor Corridor::withObjectRadius(double object_radius) const {
  Corridor c = *this;
  validate(c.path_, c.width_, c.robot_radius_, object_radius);
  c.object_radius_ = object_radius;
  return c;
}

double Corridor::violation(const Vec2& p, double radius) const {
  const PathProjection pr = path_.project(p);
  return pr.distance + radius - 0.5 * widthAtArc(pr.s);
}

}  // namespace cp
