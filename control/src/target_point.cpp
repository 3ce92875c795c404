#include "control/target_point.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

namespace {

constexpr double kAheadEps = 1e-9;

/// First waypoint strictly ahead of arc length s, or path.size() when none.
std::size_t firstAhead(const Path& path, double s) {
  const std::size_t i = path.indexAtOrAfter(s + kAheadEps);
  return path.arcLength(i) > s + kAheadEps ? i : path.size();
}

/// Last waypoint with arc length <= s_end (at least `from`).
std::size_t lastWithin(const Path& path, std::size_t from, double s_end) {
  if (!std::isfinite(s_end)) return path.size() - 1;
  std::size_t i = path.indexAtOrAfter(s_end);
  if (path.arcLength(i) > s_end && i > 0) --i;
  return std::max(i, from);
}

/// The corridor's width and zeta for a candidate, from the narrowest width `w`.
struct Bounds {
  double zeta = 1.0;
  double max_d_max = 0.0;  // Eq. 2, first line, solved for d_max
  double max_d_min = 0.0;  // Eq. 2, second line, solved for d_min
};

Bounds eq2Bounds(const Corridor& c, double w, const TargetPointConfig& cfg) {
  Bounds b;
  b.zeta = cfg.zeta_override > 0.0 ? cfg.zeta_override : inflexibility(w, c.robotRadius(), c.objectRadius());
  const double half = 0.5 * w - cappedMargin(cfg.margin, w, b.zeta, c.robotRadius(), cfg.min_d_max);
  // The object's own bound never below min_d_max (as cappedMargin): in a
  // corridor hardly wider than the object (a replan's) it would leave no target.
  const double object_bound = std::max(objectDMax(w, c.objectRadius(), cfg.object_reserve), cfg.min_d_max);
  b.max_d_max = std::min(half / b.zeta - 2.0 * c.robotRadius(), object_bound);
  b.max_d_min = half / b.zeta - c.robotRadius();
  return b;
}

/// d_min: distance from P to the path segments near the object (see header).
double dMin(const Path& path, const Vec2& p_ideal, double s_object, double reach, std::size_t target_index) {
  if (path.size() < 2) return (p_ideal - path.front()).norm();
  std::size_t lo = path.indexAtOrAfter(std::max(0.0, s_object - reach));
  if (lo > 0) --lo;
  std::size_t hi = std::min(target_index, path.indexAtOrAfter(s_object + 2.0 * reach));
  hi = std::clamp<std::size_t>(hi, lo + 1, path.size() - 1);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = lo; i < hi; ++i) best = std::min(best, distanceToSegment(p_ideal, path[i], path[i + 1]));
  return best;
}

/// d_max: largest distance from waypoints first..target to the segment O-T.
/// Returns early (with a value > stop_above) as soon as it exceeds stop_above;
/// a coarse pass over every 8th waypoint finds most violations first.
double dMax(const Path& path, const Vec2& o, const Vec2& t, std::size_t first, std::size_t target_index,
            double stop_above) {
  const Vec2 ot = t - o;
  const double len2 = ot.squaredNorm();
  const double inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  const double stop2 = stop_above >= 0.0 ? stop_above * stop_above : -1.0;
  auto dist2 = [&](std::size_t k) {
    const Vec2 ok = path[k] - o;
    const double f = std::clamp(ok.dot(ot) * inv_len2, 0.0, 1.0);
    return (ok - f * ot).squaredNorm();
  };
  constexpr std::size_t kStride = 8;
  if (std::isfinite(stop_above) && target_index - first > 2 * kStride) {
    for (std::size_t k = first + kStride / 2; k <= target_index; k += kStride) {
      const double d2 = dist2(k);
      if (d2 > stop2) return std::sqrt(d2);
    }
  }
  double worst2 = 0.0;
  for (std::size_t k = first; k <= target_index; ++k) {
    const double d2 = dist2(k);
    if (d2 > worst2) {
      worst2 = d2;
      if (worst2 > stop2) return std::sqrt(worst2);
    }
  }
  return std::sqrt(worst2);
}

Vec2 idealRobotPoint(const Corridor& c, const Vec2& o, const Vec2& t) {
  const Vec2 d = t - o;
  const double n = d.norm();
  const Vec2 u = n > 0.0 ? Vec2(d / n) : Vec2(Vec2::UnitX());
  return o - (c.robotRadius() + c.objectRadius()) * u;
}

TargetPoint atEnd(const Path& path, double s_object) {
  TargetPoint tp;
  tp.index = path.size() - 1;
  tp.point = path.back();
  tp.s_object = s_object;
  tp.lookahead = std::max(0.0, path.length() - s_object);
  tp.feasible = true;
  tp.cost = 0.0;
  return tp;
}

/// The candidate whose worst constraint excess (metres, Eq. 2 solved for
/// d_max / d_min) is smallest; scans stop early once they cannot beat the best.
std::size_t leastViolating(const Corridor& c, const Vec2& o, double s_object, std::size_t i0, std::size_t i_end,
                           const std::vector<double>& width_min, const TargetPointConfig& cfg) {
  const Path& path = c.path();
  const double reach = c.robotRadius() + c.objectRadius();
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_j = i0;
  for (std::size_t j = i_end + 1; j-- > i0;) {
    const Vec2 t = path[j];
    if (!((t - o).norm() > 0.0)) continue;
    const Bounds b = eq2Bounds(c, width_min[j], cfg);
    const double ex_min = dMin(path, idealRobotPoint(c, o, t), s_object, reach, j) - b.max_d_min;
    if (ex_min >= best) continue;
    const double d_max = dMax(path, o, t, i0, j, b.max_d_max + best);
    const double excess = std::max(ex_min, d_max - b.max_d_max);
    if (excess < best) {
      best = excess;
      best_j = j;
    }
  }
  return best <= cfg.fallback_max_excess ? best_j : i0;
}

TargetPoint fallback(const Corridor& c, const Vec2& o, double s_object, std::size_t j, const TargetPointConfig& cfg) {
  TargetPoint tp;
  tp.index = j;
  tp.point = c.path()[j];
  tp.s_object = s_object;
  tp.lookahead = c.path().arcLength(j) - s_object;
  tp.feasible = false;
  const Eq2Check e = checkEq2(c, o, s_object, j, cfg);
  tp.d_max = e.d_max;
  tp.d_min = e.d_min;
  return tp;
}

}  // namespace

double cappedMargin(double margin, double width, double zeta, double robot_radius, double min_d_max) {
  if (!(min_d_max > 0.0)) return margin;
  // (w/2 - m) / zeta - 2 r_R >= min_d_max  <=>  m <= w/2 - zeta (min_d_max + 2 r_R)
  return std::clamp(0.5 * width - zeta * (min_d_max + 2.0 * robot_radius), 0.0, std::max(0.0, margin));
}

double objectDMax(double width, double object_radius, double reserve) {
  if (!(reserve > 0.0)) return std::numeric_limits<double>::infinity();
  return 0.5 * width - object_radius - reserve;
}

double guardRoom(double half_width, double robot_radius, double object_radius, double share) {
  return std::clamp(share, 0.0, 1.0) * std::max(0.0, 2.0 * robot_radius + object_radius - half_width);
}

double insidePushAngle(double half_width, double robot_radius, double object_radius) {
  const double reach = robot_radius + object_radius;
  if (!(reach > 0.0)) return 0.5 * kPi;
  return std::asin(std::clamp((half_width - robot_radius) / reach, -1.0, 1.0));
}

double guardRoomShare(double half_width, double robot_radius, double object_radius, double share,
                      double min_angle) {
  if (min_angle > 0.0 && insidePushAngle(half_width, robot_radius, object_radius) < min_angle) return 1.0;
  return std::clamp(share, 0.0, 1.0);
}

double straightPushExcess(const Corridor& c, const Vec2& o, const Vec2& t, double s_object, double reserve,
                          double room_share, double room_min_angle) {
  const Path& path = c.path();
  const Vec2 ot = t - o;
  const double len = ot.norm();
  if (!(len > 0.0)) return std::numeric_limits<double>::infinity();
  const double s_lo = s_object - 1.0, s_hi = s_object + len + 1.0;
  auto excess = [&](const Vec2& p, double radius) {
    const PathProjection pr = path.projectWindow(p, s_lo, s_hi);
    return pr.distance + radius - 0.5 * c.widthAtArc(pr.s) + reserve;
  };
  const Vec2 u = ot / len;
  // The robot's bound as the corridor guard's: where it cannot fit beside the
  // object (2 r_R + r_O > w/2, zeta < 1) relocating may take it that far past the edge.
  const Vec2 pose = o - (c.robotRadius() + c.objectRadius()) * u;
  const double half = 0.5 * c.widthAtArc(path.projectWindow(pose, s_lo, s_hi).s);
  const double room = guardRoom(
      half, c.robotRadius(), c.objectRadius(),
      guardRoomShare(half, c.robotRadius(), c.objectRadius(), room_share, room_min_angle));
  double worst = excess(pose, c.robotRadius()) - room;
  // An object already past its bound may keep that excess, not grow it.
  const double allowed = std::max(0.0, excess(o, c.objectRadius()));
  constexpr double kStep = 0.02;
  const int n = static_cast<int>(std::ceil(len / kStep));
  for (int k = 1; k <= n; ++k) worst = std::max(worst, excess(o + (len * k / n) * u, c.objectRadius()) - allowed);
  return worst;
}

std::size_t nearestFittingTarget(const Corridor& c, const Vec2& o, double s_object, std::size_t i0,
                                 std::size_t i_end, double reserve, double max_miss, double room_share,
                                 double room_min_angle) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_j = i0;
  for (std::size_t j = i0; j <= i_end; ++j) {
    const double e = straightPushExcess(c, o, c.path()[j], s_object, reserve, room_share, room_min_angle);
    if (e <= 0.0) return j;
    if (e < best) {
      best = e;
      best_j = j;
    }
  }
  return best <= max_miss ? best_j : i0;
}

bool straightPushFits(const Corridor& c, const Vec2& o, const Vec2& t, double s_object, double reserve,
                      double room_share, double room_min_angle) {
  return straightPushExcess(c, o, t, s_object, reserve, room_share, room_min_angle) <= 0.0;
}

Eq2Check checkEq2(const Corridor& c, const Vec2& o, double s_object, std::size_t target_index,
                  const TargetPointConfig& cfg) {
  const Path& path = c.path();
  Eq2Check e;
  const std::size_t i0 = std::min(firstAhead(path, s_object), target_index);
  e.width = c.widthAt(i0);
  for (std::size_t k = i0; k <= target_index; ++k) e.width = std::min(e.width, c.widthAt(k));
  const Bounds b = eq2Bounds(c, e.width, cfg);
  e.zeta = b.zeta;
  const Vec2 t = path[target_index];
  e.d_max = dMax(path, o, t, i0, target_index, std::numeric_limits<double>::infinity());
  e.d_min = dMin(path, idealRobotPoint(c, o, t), s_object, c.robotRadius() + c.objectRadius(), target_index);
  e.satisfied = e.d_max <= b.max_d_max && e.d_min <= b.max_d_min;
  return e;
}

TargetPointSelector::TargetPointSelector(const Corridor& corridor, TargetPointConfig config) {
  reset(corridor, config);
}

void TargetPointSelector::reset(const Corridor& corridor, TargetPointConfig config) {
  corridor_ = corridor;
  config_ = config;
  s_last_ = 0.0;
  tracking_ = false;
  have_prev_ = false;
  prev_index_ = 0;
  width_min_.assign(corridor_.path().size(), corridor_.width());
}

TargetPoint TargetPointSelector::select(const Vec2& o, bool fit_anywhere) {
  const Path& path = corridor_.path();
  const double reach = corridor_.robotRadius() + corridor_.objectRadius();

  // Projection: a window around the last one; the whole path only when the
  // object is not near the window (first tick, or a jump in perception).
  PathProjection pr;
  if (tracking_) pr = path.projectWindow(o, s_last_ - 1.0, s_last_ + 2.0);
  if (!tracking_ || pr.distance > 0.5 * corridor_.width()) {
    const PathProjection global = path.project(o);
    if (!tracking_ || global.distance < pr.distance) pr = global;
  }
  tracking_ = true;
  s_last_ = pr.s;

  const std::size_t i0 = firstAhead(path, pr.s);
  if (i0 >= path.size()) return atEnd(path, pr.s);
  const std::size_t i_end = lastWithin(path, i0, pr.s + config_.max_lookahead);

  // Narrowest width between the projection and each candidate (a running min).
  if (corridor_.hasWidthProfile()) {
    double w = corridor_.widthAt(i0);
    for (std::size_t k = i0; k <= i_end; ++k) width_min_[k] = w = std::min(w, corridor_.widthAt(k));
  }

  // d_min <= the distance from P to any path point; two near the object
  // (its projection, and r_R + r_O behind it) settle the d_min constraint for
  // most candidates without a scan (only feasibility matters for the choice).
  const Vec2 near_a = pr.point, near_b = path.pointAt(pr.s - reach);

  // Far to near: J >= 1/d(O,Q) lets nearer candidates be skipped in O(1) once
  // a far one is feasible, and bounds each d_max scan.
  TargetPoint best;
  for (std::size_t j = i_end + 1; j-- > i0;) {
    const Vec2 t = path[j];
    const double d = (t - o).norm();
    if (!(d > 0.0)) continue;
    const double lower = 1.0 / d;
    if (lower >= best.cost) continue;
    const Bounds b = eq2Bounds(corridor_, width_min_[j], config_);
    if (b.max_d_max < 0.0 || b.max_d_min < 0.0) continue;
    const Vec2 p_ideal = o - (reach / d) * (t - o);
    const double quick = std::min((p_ideal - near_a).norm(), (p_ideal - near_b).norm());
    if (quick > b.max_d_min && dMin(path, p_ideal, pr.s, reach, j) > b.max_d_min) continue;
    const double stop = std::min(b.max_d_max, (best.cost - lower) / b.zeta);
    const double d_max = dMax(path, o, t, i0, j, stop);
    if (d_max > stop) continue;
    const double cost = lower + b.zeta * d_max;
    if (cost < best.cost) {
      best.cost = cost;
      best.index = j;
      best.d_max = d_max;
      best.feasible = true;
    }
  }
  if (best.feasible) {
    best.d_min = dMin(path, idealRobotPoint(corridor_, o, path[best.index]), pr.s, reach, best.index);
    have_prev_ = true;
    prev_index_ = best.index;
  } else {
    if (config_.hold_excess > 0.0 && have_prev_ && prev_index_ >= i0 && prev_index_ <= i_end) {
      const Eq2Check e = checkEq2(corridor_, o, pr.s, prev_index_, config_);
      const Bounds b = eq2Bounds(corridor_, e.width, config_);
      if (std::max(e.d_max - b.max_d_max, e.d_min - b.max_d_min) <= config_.hold_excess)
        return fallback(corridor_, o, pr.s, prev_index_, config_);
    }
    have_prev_ = false;
    std::size_t j = i0;
    const bool near_end = fit_anywhere || path.length() - pr.s <= config_.fit_fallback_range;
    const std::size_t fit =
        near_end ? nearestFittingTarget(corridor_, o, pr.s, i0, i_end, config_.fit_reserve, config_.fit_max_miss,
                                             config_.room_share, config_.room_min_angle)
                 : path.size();
    if (fit < path.size())
      j = fit;
    else if (config_.least_violation_fallback)
      j = leastViolating(corridor_, o, pr.s, i0, i_end, width_min_, config_);
    else if (config_.fallback_lookahead > 0.0)
      j = lastWithin(path, i0, pr.s + config_.fallback_lookahead);
    return fallback(corridor_, o, pr.s, j, config_);
  }
  best.point = path[best.index];
  best.s_object = pr.s;
  best.lookahead = path.arcLength(best.index) - pr.s;
  return best;
}

TargetPoint selectTargetNaive(const Corridor& c, const Vec2& o, const TargetPointConfig& cfg) {
  const Path& path = c.path();
  const PathProjection pr = path.project(o);
  const std::size_t i0 = firstAhead(path, pr.s);
  if (i0 >= path.size()) return atEnd(path, pr.s);
  const std::size_t i_end = lastWithin(path, i0, pr.s + cfg.max_lookahead);
  const double reach = c.robotRadius() + c.objectRadius();
  TargetPoint best;
  for (std::size_t j = i0; j <= i_end; ++j) {
    const Vec2 t = path[j];
    const double d = (t - o).norm();
    if (!(d > 0.0)) continue;
    double w = c.widthAt(i0);
    for (std::size_t k = i0; k <= j; ++k) w = std::min(w, c.widthAt(k));
    const Bounds b = eq2Bounds(c, w, cfg);
    const double d_max = dMax(path, o, t, i0, j, std::numeric_limits<double>::infinity());
    const double d_min = dMin(path, idealRobotPoint(c, o, t), pr.s, reach, j);
    if (d_max > b.max_d_max || d_min > b.max_d_min) continue;
    const double cost = 1.0 / d + b.zeta * d_max;
    if (cost <= best.cost) {  // ties: the farther candidate, as the selector
      best.cost = cost;
      best.index = j;
      best.d_max = d_max;
      best.d_min = d_min;
      best.feasible = true;
    }
  }
  if (!best.feasible) {
    std::size_t j = i0;
    if (cfg.least_violation_fallback) {
      std::vector<double> width_min(path.size(), c.width());
      double w = c.widthAt(i0);
      for (std::size_t k = i0; k <= i_end; ++k) width_min[k] = w = std::min(w, c.widthAt(k));
      j = leastViolating(c, o, pr.s, i0, i_end, width_min, cfg);
    }
    return fallback(c, o, pr.s, j, cfg);
  }
  best.point = path[best.index];
  best.s_object = pr.s;
  best.lookahead = path.arcLength(best.index) - pr.s;
  return best;
}

}  // namespace cp::control
