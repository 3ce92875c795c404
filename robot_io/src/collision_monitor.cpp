#include "robot_io/collision_monitor.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::robot_io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// s between the predicted positions of a mover checked against the corridor:
/// a person at 1.4 m/s moves 0.14 m between samples, less than their radius.
constexpr double kCorridorSampleStep = 0.1;
/// m/s: slower commands count as "not translating" for the distance sensors.
constexpr double kMinTranslation = 1e-3;

Vec2 linear(const Twist2& t) { return {t.vx, t.vy}; }

}  // namespace

const char* toString(MonitorVerdict v) {
  switch (v) {
    case MonitorVerdict::Clear: return "clear";
    case MonitorVerdict::Slowdown: return "slowdown";
    case MonitorVerdict::Stop: return "stop";
  }
  return "clear";
}

double stopDistance(double speed, const CollisionMonitorParams& p) {
  const double v = std::max(0.0, speed);
  const double braking = p.deceleration > 0.0 ? v * v / (2.0 * p.deceleration) : kInf;
  return braking + v * p.latency + p.stop_margin;
}

double slowdownScale(double travel, double stop_distance, double slowdown_distance) {
  if (!(travel > stop_distance)) return 0.0;  // NaN stops too
  if (slowdown_distance <= 0.0) return 1.0;
  return std::clamp((travel - stop_distance) / slowdown_distance, 0.0, 1.0);
}

std::optional<MovingObstacle> moverAt(const MovingObstacle& m, double now, const CollisionMonitorParams& p) {
  if (m.stamp < 0.0 || !isFinite(m.position)) return std::nullopt;
  const double age = std::max(0.0, now - m.stamp);
  MovingObstacle out = m;
  if (age <= p.mover_timeout) {
    if (isFinite(m.velocity)) out.position = m.position + m.velocity * age;
    else out.velocity = Vec2::Zero();
    return out;
  }
  if (age <= p.mover_timeout + p.mover_hold) {
    out.velocity = Vec2::Zero();  // unseen for a while: it may still stand where it was
    return out;
  }
  return std::nullopt;
}

double travelToContact(const Vec2& p, double radius, const Vec2& velocity, const MovingObstacle& m,
                       double margin, double horizon) {
  const Vec2 d = m.position - p;             // mover relative to the disc
  const Vec2 w = m.velocity - velocity;      // its velocity relative to the disc
  const double reach = radius + m.radius + margin;
  const double c = d.squaredNorm() - reach * reach;
  if (c <= 0.0) return velocity.dot(d) > 0.0 ? 0.0 : kInf;  // overlapping: only moving into it counts
  const double a = w.squaredNorm();
  const double b = d.dot(w);
  if (a <= 1e-12 || b >= 0.0) return kInf;   // not closing in
  const double disc = b * b - a * c;
  if (disc < 0.0) return kInf;               // they pass each other
  const double t = (-b - std::sqrt(disc)) / a;
  if (t > horizon) return kInf;
  return velocity.norm() * t;
}

double corridorTravelToMover(const Corridor& corridor, const Vec2& object, double object_radius,
                             const MovingObstacle& m, double ahead, double horizon, double margin) {
  const Path& path = corridor.path();
  if (path.size() < 2) return kInf;
  const double s_object = path.project(object).s;
  const double s_end = s_object + ahead + m.radius;
  const Vec2 start = path.pointAt(s_object);
  const Vec2 tangent = path.tangentAt(s_object);
  double best = kInf;
  const int steps = std::max(0, static_cast<int>(std::ceil(horizon / kCorridorSampleStep)));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(horizon, k * kCorridorSampleStep);
    const Vec2 q = m.position + m.velocity * t;
    const PathProjection proj = path.projectWindow(q, s_object, s_end);
    // The window starts at the object: a mover behind it projects onto the
    // window's start too, but lies behind the object along the path.
    if (proj.s <= s_object + 1e-9 && (q - start).dot(tangent) < 0.0) continue;
    if (proj.distance > 0.5 * corridor.widthAtArc(proj.s) + m.radius) continue;
    if (proj.s - s_object > ahead + m.radius) continue;
    best = std::min(best, std::max(0.0, proj.s - s_object - object_radius - m.radius - margin));
  }
  return best;
}

double sweptTravelToPoint(const Vec2& point, const Vec2& velocity, double radius, double max_travel) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (velocity.norm() < 1e-12) return kInf;
  const Vec2 u = velocity.normalized();
  const double along = point.dot(u);
  const double beside = std::abs(u.x() * point.y() - u.y() * point.x());
  if (along <= 0.0 || beside >= radius) return kInf;
  const double travel = along - std::sqrt(radius * radius - beside * beside);  // the disc's front meets it
  return travel < max_travel ? std::max(0.0, travel) : kInf;
}

std::optional<RangeHit> rangeStop(const MonitorInput& in, const CollisionMonitorParams& p) {
  if (!in.movers || in.movers->ranges.empty() || in.movers->ranges_stamp < 0.0) return std::nullopt;
  if (in.now - in.movers->ranges_stamp > p.range_timeout) return std::nullopt;
  const Vec2 v = linear(in.cmd);
  if (v.norm() < kMinTranslation) return std::nullopt;
  const double heading = std::atan2(v.y(), v.x());  // robot frame
  std::optional<RangeHit> hit;
  for (const RangeReading& r : in.movers->ranges) {
    if (!std::isfinite(r.distance) || r.distance >= r.max_range || r.distance >= p.range_stop_distance) continue;
    if (std::abs(angleDiff(r.bearing, heading)) > p.range_cone) continue;
    const Vec2 local = (in.robot_radius + std::max(0.0, r.distance)) * Vec2(std::cos(r.bearing), std::sin(r.bearing));
    if (!std::isfinite(sweptTravelToPoint(local, v, in.robot_radius, p.range_stop_distance)))
      continue;
    const Vec2 seen = in.robot.transformToWorld(local);
    // The object the robot pushes is in front of the sensors: not a mover.
    if (in.object_known && (seen - in.object).norm() <= in.object_radius + p.object_tolerance) continue;
    if (!hit || r.distance < hit->distance) hit = RangeHit{r.bearing, r.distance};
  }
  return hit;
}

MonitorResult checkCollision(const MonitorInput& in, const CollisionMonitorParams& p) {
  MonitorResult res;
  if (!p.enabled) return res;
  const Vec2 v = in.robot.rotateToWorld(linear(in.cmd));
  const double speed = std::max(in.current_speed, v.norm());
  res.stop_distance = stopDistance(speed, p);
  res.slowdown_distance = p.slowdown_distance;
  if (v.norm() > 1e-9) res.direction = v.normalized();
  const Vec2 robot = in.robot.position();
  // The object moves with the robot only while the robot drives towards it.
  const bool object_swept = in.object_known && v.dot(in.object - robot) > 0.0;
  res.object_swept = object_swept;
  const char* where = "";
  if (in.movers) {
    for (const MovingObstacle& seen : in.movers->movers) {
      const std::optional<MovingObstacle> m = moverAt(seen, in.now, p);
      if (!m) continue;
      double gap = (m->position - robot).norm() - in.robot_radius - m->radius;
      if (in.object_known) gap = std::min(gap, (m->position - in.object).norm() - in.object_radius - m->radius);
      if (gap < res.clearance) res.clearance = gap;
      auto consider = [&](double travel, const char* zone) {
        if (travel < res.travel) res.travel = travel, res.mover_id = m->id, where = zone;
      };
      consider(travelToContact(robot, in.robot_radius, v, *m, 0.0, p.horizon), "the robot's path");
      if (object_swept)
        consider(travelToContact(in.object, in.object_radius, v, *m, 0.0, p.horizon), "the object's path");
      if (in.corridor && in.object_known)
        consider(corridorTravelToMover(*in.corridor, in.object, in.object_radius, *m, p.corridor_ahead, p.horizon,
                                       0.0),
                 "the corridor ahead");
    }
  }
  res.scale = slowdownScale(res.travel, res.stop_distance, p.slowdown_distance);
  if (res.scale < p.min_scale) res.scale = 0.0;
  if (std::isfinite(res.travel) && res.scale < 1.0)
    res.reason = fmt::format("mover {} in {}: {:.2f} m to contact (stop zone {:.2f} m)", res.mover_id, where,
                             res.travel, res.stop_distance);
  if (const std::optional<RangeHit> hit = rangeStop(in, p)) {
    res.scale = 0.0;
    res.mover_id = -1;
    res.travel = 0.0;
    res.reason = fmt::format("distance sensor at {:.0f} deg: {:.2f} m", rad2deg(hit->bearing), hit->distance);
  }
  res.verdict = res.scale <= 0.0 ? MonitorVerdict::Stop : res.scale < 1.0 ? MonitorVerdict::Slowdown
                                                                          : MonitorVerdict::Clear;
  return res;
}

Twist2 applyMonitor(const Twist2& cmd, const MonitorResult& r) {
  if (r.verdict == MonitorVerdict::Stop) return Twist2{};
  Twist2 out = cmd;
  out.vx *= r.scale, out.vy *= r.scale, out.wz *= r.scale;
  return out;
}

}  // namespace cp::robot_io
