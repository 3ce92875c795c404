#include "control/authors_target.hpp"

#include <cmath>
#include <limits>

namespace cp::control {

namespace {
/// Distance of p from the infinite line through a and b (a point when a == b).
double distanceToLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double n = d.norm();
  if (!(n > 0.0)) return (p - a).norm();
  return std::abs(d.x() * (a.y() - p.y()) - (a.x() - p.x()) * d.y()) / n;
}
}  // namespace

void AuthorsTargetSelector::reset(const Corridor& corridor, double start_lookahead, bool hold,
                                  double curve_robot_term) {
  corridor_ = corridor;
  curve_robot_term_ = curve_robot_term;
  start_lookahead_ = start_lookahead;
  hold_ = hold;
  have_current_ = false;
  current_ = AuthorsTarget{};
}

std::size_t AuthorsTargetSelector::fixedLookahead(std::size_t from) const {
  const Path& path = corridor_.path();
  std::size_t best = from;
  double best_err = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < path.size(); ++i) {
    const double err = std::abs((path[i] - path[from]).norm() - start_lookahead_);
    if (err < best_err) best_err = err, best = i;
  }
  return best;
}

AuthorsTarget AuthorsTargetSelector::select(const Vec2& o) {
  const Path& path = corridor_.path();
  const std::size_t n = path.size();
  std::size_t nearest = 0;
  double d_near = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (path[i] - o).norm();
    if (d < d_near) d_near = d, nearest = i;
  }
  AuthorsTarget out;
  out.nearest = nearest;
  std::size_t chosen = nearest;
  if ((path[n - 1] - path[nearest]).norm() < start_lookahead_) {
    chosen = n - 1;
    out.feasible = true;
  } else {
    const double r_r = corridor_.robotRadius();
    const double half = 0.5 * corridor_.width();
    const double zeta = corridor_.zeta();
    // The ideal robot point lies behind O on the line to the current target.
    const Vec2 towards = have_current_ ? current_.point : path[fixedLookahead(nearest)];
    const Vec2 dir = towards - o;
    const Vec2 u = dir.norm() > 0.0 ? Vec2(dir / dir.norm()) : Vec2(Vec2::UnitX());
    const Vec2 ideal = o - (r_r + corridor_.objectRadius()) * u;
    double d_min = std::numeric_limits<double>::infinity();
    for (std::size_t l = 1; l <= nearest && l < n; ++l) d_min = std::min(d_min, (path[l] - ideal).norm());
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = nearest + 1; i < n; ++i) {
      d_min = std::min(d_min, (path[i] - ideal).norm());  // waypoints 1..i
      double d_max = 0.0;
      for (std::size_t j = nearest; j < i; ++j) d_max = std::max(d_max, distanceToLine(path[j], o, path[i]));
      const bool ok =
          half - zeta * (d_max + curve_robot_term_ * r_r) > 0.0 && half - zeta * (d_min + r_r) > 0.0;
      const double d = (path[i] - o).norm();
      const double cost = ok && d > 0.0 ? 1.0 / d + zeta * d_max : std::numeric_limits<double>::infinity();
      if (cost < best) best = cost, chosen = i, out.feasible = true;
    }
  }
  if (chosen < 3 && nearest < 3) {
    chosen = fixedLookahead(nearest);
  } else if (hold_ && have_current_ && chosen == nearest + 1) {
    out.point = current_.point;
    out.index = current_.index;
    out.held = true;
    current_ = out;
    return out;
  }
  out.index = chosen;
  out.point = path[chosen];
  current_ = out;
  have_current_ = true;
  return out;
}

}  // namespace cp::control
