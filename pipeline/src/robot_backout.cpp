#include "pipeline/robot_backout.hpp"

#include <algorithm>

#include "planning/clearance_field.hpp"

namespace cp::pipeline {

bool robotWedged(const OccupancyGrid& map, const Vec2& at, double radius, double clear, bool bumper) {
  if (bumper) return true;
  const planning::ClearanceField field(map);
  return field.clearance(at) < radius + clear;
}

BackoutResult backOut(StateSource& source, robot_io::Driver& driver, const robot_io::SafetyParams& safety,
                      const OccupancyGrid& map, double radius, const BackoutParams& p, TickState& st) {
  BackoutResult res;
  const planning::ClearanceField field(map);
  robot_io::SafetyParams sp = safety;
  sp.stop_on_bumper = false;  // the bumper is what the robot backs out of
  robot_io::SafetyLayer layer(driver, sp);
  bool first = true;
  Vec2 start = Vec2::Zero(), last = Vec2::Zero();
  double t0 = 0.0;
  for (;;) {
    if (!source.next(st)) {
      layer.halt(st.t);
      res.input_ended = true;
      res.reason = source.endReason();
      return res;
    }
    const Vec2 at = st.robot.position();
    if (first) {
      first = false;
      start = last = at;
      t0 = st.t;
    }
    res.moved_m += (at - last).norm();
    last = at;
    if (p.stop_requested && p.stop_requested()) {
      layer.stop("operator stop");
      res.stopped = true;
      res.reason = "operator stop";
      return res;
    }
    const bool bumper = driver.bumper();
    const double c = field.clearance(at) - radius;
    if (!bumper && c >= p.clear) {
      layer.halt(st.t);
      res.freed = true;
      return res;
    }
    res.needed = true;
    if ((at - start).norm() > p.most || st.t - t0 > p.time_limit) {
      layer.halt(st.t);
      res.reason = bumper ? "the bumper still pressed" : "still too close to an obstacle";
      return res;
    }
    // Straight away from the nearest obstacle, at the robot's present yaw.
    const Vec2 v = st.robot.rotateToLocal(Vec2(field.gradient(at) * p.speed));
    layer.apply(Twist2{v.x(), v.y(), 0.0}, st.t, st.robot_ok ? st.robot_age : -1.0);
  }
}

}  // namespace cp::pipeline
