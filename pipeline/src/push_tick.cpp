#include "pipeline/push_tick.hpp"

#include <algorithm>
#include <cmath>

#include "core/clock.hpp"
#include "robot_io/wall_slide.hpp"

namespace cp::pipeline {

PushTick::PushTick(control::PushController& controller, robot_io::SafetyLayer& safety, double stale_timeout)
    : controller_(controller), safety_(safety), stale_timeout_(stale_timeout) {
  monitor_.enabled = false;
}

void PushTick::setMonitor(const robot_io::CollisionMonitorParams& params, double robot_radius) {
  monitor_ = params;
  robot_radius_ = robot_radius;
}

Twist2 PushTick::hold(const TickState& st) {
  last_sent_ = safety_.apply(Twist2{}, st.t, st.robot_age);
  return last_sent_;
}

TickOutcome PushTick::step(TickState& st, double object_radius) {
  TickOutcome o;
  control::SkillInput in;
  in.t = st.t;
  in.robot = st.robot;
  in.object = st.object;
  in.object_radius = object_radius;
  in.object_yaw = st.object_yaw;
  // The estimator predicts through a short dropout; the skill sees the
  // object as lost only once its fix is older than the staleness timeout
  // (or, for a camera on the robot, than the expected absence).
  const double object_age = st.judgedObjectAge();
  in.object_visible = st.object_ok && object_age < stale_timeout_;
  in.held = held_;
  const double t0 = monotonicNow();
  o.out = controller_.step(in);
  if (room_) {
    const Vec2 at = st.robot.position();
    o.out.cmd = robot_io::slideAlongObstacle(o.out.cmd, st.robot, room_->gradient(at),
                                             room_->clearance(at) - robot_radius_, room_band_);
  }
  const double t1 = monotonicNow();
  // The collision monitor, after the skill and before the safety layer.
  robot_io::MonitorInput mi;
  mi.now = st.t;
  mi.robot = st.robot;
  mi.robot_radius = robot_radius_;
  mi.cmd = o.out.cmd;
  mi.current_speed = std::hypot(last_sent_.vx, last_sent_.vy);
  // The object's last estimate, also while unseen (a camera on the robot
  // loses it when relocating beside it): the distance sensors that see it
  // then must still know it for the object, not a person.
  mi.object_known = isFinite(st.object) && (st.object_ok || st.object_age < 1e8);
  mi.object = st.object;
  mi.object_radius = object_radius;
  mi.corridor = corridor_;
  mi.movers = &st.movers;
  o.monitor = robot_io::checkCollision(mi, monitor_);
  const double state_age = std::max(st.robot_age, object_age);
  if (o.monitor.verdict == robot_io::MonitorVerdict::Stop)
    o.sent = safety_.halt(st.t);
  else
    o.sent = safety_.apply(robot_io::applyMonitor(o.out.cmd, o.monitor), st.t, state_age);
  const double t2 = monotonicNow();
  o.stale = safety_.lastVerdict() == robot_io::SafetyVerdict::StaleState;
  held_ = o.monitor.verdict == robot_io::MonitorVerdict::Stop;
  last_sent_ = o.sent;
  st.times.skill_ms = 1e3 * (t1 - t0);
  st.times.send_ms = 1e3 * (t2 - t1);
  return o;
}

TelemetryRow telemetryRow(const TickState& st, const control::SkillOutput* out, const Twist2& sent,
                          const robot_io::MonitorResult* monitor) {
  TelemetryRow row;
  if (out) control::fillTelemetry(*out, row);
  row.t = st.t;
  if (st.robot_ok) row.robot_x = st.robot.x, row.robot_y = st.robot.y, row.robot_yaw = st.robot.yaw;
  if (st.object_ok) {
    row.object_x = st.object.x(), row.object_y = st.object.y(), row.object_r = st.object_radius;
    row.object_yaw = st.object_yaw;
  }
  row.cmd_vx = sent.vx, row.cmd_vy = sent.vy, row.cmd_wz = sent.wz;
  if (!out) row.state = "approach";
  row.t_detect_ms = st.times.detect_ms;
  row.t_estimate_ms = st.times.estimate_ms;
  row.t_skill_ms = st.times.skill_ms;
  row.t_send_ms = st.times.send_ms;
  if (monitor) {
    row.monitor = robot_io::toString(monitor->verdict);
    row.monitor_scale = monitor->scale;
    if (std::isfinite(monitor->clearance)) row.mover_clearance = monitor->clearance;
  }
  return row;
}

}  // namespace cp::pipeline
