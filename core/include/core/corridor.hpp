#pragma once
// The pushing corridor C(Q, w) of the paper (Sec. IV): a path, a width, and the
// radii of robot and object that give the inflexibility factor zeta.
#include <vector>

#include "core/path.hpp"

namespace cp {

/// zeta = min(1, w / (4 (r_R + r_O))), exactly as in Sec. IV.
double inflexibility(double width, double robot_radius, double object_radius);

class Corridor {
 public:
  Corridor() = default;
  /// Fixed width, as in the paper. Throws InputError on a non-positive width
  /// or radius, or on an empty path.
  Corridor(Path path, double width, double robot_radius, double object_radius);
  /// A width per waypoint (our extension); `widths.size()` must equal the
  /// path's size. width() is then the minimum.
  Corridor(Path path, std::vector<double> widths, double robot_radius, double object_radius);

  const Path& path() const { return path_; }
  double width() const { return width_; }
  /// Width at waypoint i (the fixed width when no profile was given).
  double widthAt(std::size_t i) const { return widths_.empty() ? width_ : widths_[i]; }
  /// Width at arc length s, interpolated along the profile.
  double widthAtArc(double s) const;
  bool hasWidthProfile() const { return !widths_.empty(); }
  const std::vector<double>& widths() const { return widths_; }

  double robotRadius() const { return robot_radius_; }
  double objectRadius() const { return object_radius_; }
  /// zeta from the minimum width.
  double zeta() const { return inflexibility(width_, robot_radius_, object_radius_); }
  /// zeta at waypoint i, from the local width.
  double zetaAt(std::size_t i) const {
    return inflexibility(widthAt(i), robot_radius_, object_radius_);
  }

  /// The same corridor with another object radius (the radius is estimated
  /// after the path is planned).
  Corridor withObjectRadius(double object_radius) const;

  /// How far a disc of radius r at p reaches past the corridor edge (> 0 means
  /// a violation), using the width at its projection.
  double violation(const Vec2& p, double radius) const;

 private:
  Path path_;
  double width_ = 0.0;
  std::vector<double> widths_;
  double robot_radius_ = 0.23;
  double object_radius_ = 0.12;
};

}  // namespace cp
