#include "pipeline/robot_travel.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::pipeline {

namespace {

// The robot's progress along the path: its projection within a metre past
// the last one (so it never steers backwards, nor skips to a later leg of
// a U that passes near).
double progress(const Path& path, const Vec2& at, double s) {
  return std::max(s, path.projectWindow(at, s, s + 1.0).s);
}

// The point to steer at: `lookahead` of arc past the robot's projection,
// halved (down to 5 cm) while the straight line to it would bring the
// robot's disc closer to an obstacle than room_margin (or than it stands
// now, when it stands closer already); the 5 cm point when none fits.
Vec2 steerPoint(const Path& path, const Vec2& at, const TravelParams& p, double s) {
  if (!p.room) return path.pointAt(s + p.lookahead);
  const double need = std::min(p.radius + p.room_margin, p.room->clearance(at) - 1e-3);
  double ahead = p.lookahead;
  for (; ahead > 0.05; ahead *= 0.5)
    if (p.room->segmentClear(at, path.pointAt(s + ahead), need)) break;
  return path.pointAt(s + std::max(ahead, 0.05));
}

}  // namespace

TravelResult travelAlong(StateSource& source, robot_io::SafetyLayer& safety, const Path& path, const Vec2& face,
                         const TravelParams& p, TickState& st) {
  TravelResult res;
  if (path.size() < 2) {
    res.arrived = true;
    return res;
  }
  double s = 0.0;
  double t0 = -1.0;
  for (;;) {
    if (!source.next(st)) {
      safety.halt(st.t);
      res.input_ended = true;
      res.reason = source.endReason();
      return res;
    }
    if (t0 < 0.0) t0 = st.t;
    if (p.stop_requested && p.stop_requested()) {
      safety.stop("operator stop");
      res.stopped = true;
      res.reason = "operator stop";
      return res;
    }
    res.time_s = st.t - t0;
    const Vec2 at = st.robot.position();
    const double to_end = (path.back() - at).norm();
    if (to_end <= p.arrive) {
      safety.halt(st.t);
      res.arrived = true;
      return res;
    }
    if (res.time_s > p.time_limit || safety.stopped()) {
      safety.halt(st.t);
      res.reason = safety.stopped() ? "stopped: " + safety.stopReason() : "time limit";
      return res;
    }
    // Full speed along the path, slowing over the last half metre.
    s = progress(path, at, s);
    const Vec2 aim = steerPoint(path, at, p, s) - at;
    const double speed = p.speed * std::clamp(to_end / 0.5, 0.2, 1.0);
    const Vec2 v_world = aim.norm() > 1e-9 ? Vec2(aim.normalized() * speed) : Vec2::Zero();
    const Vec2 v = st.robot.rotateToLocal(v_world);
    const Vec2 to_face = face - at;
    const double yaw_err = wrapAngle(std::atan2(to_face.y(), to_face.x()) - st.robot.yaw);
    const double wz = std::clamp(p.yaw_gain * yaw_err, -p.max_yaw_rate, p.max_yaw_rate);
    safety.apply(Twist2{v.x(), v.y(), wz}, st.t, st.robot_ok ? st.robot_age : -1.0);
  }
}

}  // namespace cp::pipeline
