#include "pipeline/push_tick.hpp"

#include <algorithm>

#include "core/clock.hpp"

namespace cp::pipeline {

PushTick::PushTick(control::PushController& controller, robot_io::SafetyLayer& safety, double stale_timeout)
    : controller_(controller), safety_(safety), stale_timeout_(stale_timeout) {}

Twist2 PushTick::hold(const TickState& st) { return safety_.apply(Twist2{}, st.t, st.robot_age); }

TickOutcome PushTick::step(TickState& st, double object_radius) {
  TickOutcome o;
  control::SkillInput in;
  in.t = st.t;
  in.robot = st.robot;
  in.object = st.object;
  in.object_radius = object_radius;
  // The estimator predicts through a short dropout; the skill sees the
  // object as lost only once its fix is older than the staleness timeout
  // (or, for a camera on the robot, than the expected absence).
  const double object_age = st.judgedObjectAge();
  in.object_visible = st.object_ok && object_age < stale_timeout_;
  const double t0 = monotonicNow();
  o.out = controller_.step(in);
  const double t1 = monotonicNow();
  o.sent = safety_.apply(o.out.cmd, st.t, std::max(st.robot_age, object_age));
  const double t2 = monotonicNow();
  o.stale = safety_.lastVerdict() == robot_io::SafetyVerdict::StaleState;
  st.times.skill_ms = 1e3 * (t1 - t0);
  st.times.send_ms = 1e3 * (t2 - t1);
  return o;
}

TelemetryRow telemetryRow(const TickState& st, const control::SkillOutput* out, const Twist2& sent) {
  TelemetryRow row;
  if (out) control::fillTelemetry(*out, row);
  row.t = st.t;
  if (st.robot_ok) row.robot_x = st.robot.x, row.robot_y = st.robot.y, row.robot_yaw = st.robot.yaw;
  if (st.object_ok) row.object_x = st.object.x(), row.object_y = st.object.y(), row.object_r = st.object_radius;
  row.cmd_vx = sent.vx, row.cmd_vy = sent.vy, row.cmd_wz = sent.wz;
  if (!out) row.state = "approach";
  row.t_detect_ms = st.times.detect_ms;
  row.t_estimate_ms = st.times.estimate_ms;
  row.t_skill_ms = st.times.skill_ms;
  row.t_send_ms = st.times.send_ms;
  return row;
}

}  // namespace cp::pipeline
