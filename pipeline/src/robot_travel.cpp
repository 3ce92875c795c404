#include "pipeline/robot_travel.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::pipeline {

namespace {

// The point `ahead` metres along the path past the waypoint nearest `p`
// (searched from `from` on, so the robot never steers backwards).
Vec2 lookaheadPoint(const Path& path, const Vec2& p, double ahead, std::size_t& from) {
  std::size_t best = from;
  double best_d = (path[from] - p).norm();
  for (std::size_t i = from + 1; i < path.size(); ++i) {
    const double d = (path[i] - p).norm();
    if (d < best_d) best_d = d, best = i;
  }
  from = best;
  const double target = path.arcLength(best) + ahead;
  for (std::size_t i = best; i < path.size(); ++i)
    if (path.arcLength(i) >= target) return path[i];
  return path.back();
}

}  // namespace

TravelResult travelAlong(StateSource& source, robot_io::SafetyLayer& safety, const Path& path, const Vec2& face,
                         const TravelParams& p, TickState& st) {
  TravelResult res;
  if (path.size() < 2) {
    res.arrived = true;
    return res;
  }
  std::size_t from = 0;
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
    const Vec2 aim = lookaheadPoint(path, at, p.lookahead, from) - at;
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
