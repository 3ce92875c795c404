#include "pipeline/push_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "pipeline/mover_wait.hpp"

namespace cp::pipeline {

namespace {

double percentile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace

void summariseTimes(const std::vector<StageTimes>& times, StageTimes& median, StageTimes& p99) {
  auto column = [&](double StageTimes::*m) {
    std::vector<double> v;
    v.reserve(times.size());
    for (const auto& t : times) v.push_back(t.*m);
    median.*m = percentile(v, 0.5);
    p99.*m = percentile(v, 0.99);
  };
  column(&StageTimes::detect_ms);
  column(&StageTimes::estimate_ms);
  column(&StageTimes::skill_ms);
  column(&StageTimes::send_ms);
}

PushSession::PushSession(const SessionParams& params, PlanFn plan, control::PushController& controller,
                         robot_io::SafetyLayer& safety)
    : params_(params), plan_(std::move(plan)), controller_(controller), safety_(safety),
      tick_(controller, safety, params.stale_timeout) {}

void PushSession::notifyTick(const TickState& st, const control::SkillOutput* out, const Twist2& sent,
                             const Corridor* corridor, TelemetryRow& row, const robot_io::MonitorResult* monitor) {
  times_.push_back(st.times);
  const TickRecord rec{st, out, sent, row, monitor};
  for (SessionObserver* o : observers_) o->onTick(rec);
  const bool wanted = std::any_of(observers_.begin(), observers_.end(), [](const SessionObserver* o) { return o->wantsFrames(); });
  if (st.frame.empty() || !wanted) return;
  cv::Mat overlay = st.frame.clone();  // the source's frame stays as it was seen (the recorder has it)
  if (overlay_) overlay_(overlay, corridor, st, out);
  for (SessionObserver* o : observers_)
    if (o->wantsFrames()) o->onFrame(overlay, rec);
}

SessionResult PushSession::run(StateSource& source) {
  SessionResult res;
  times_.clear();
  TickState st;
  auto finish = [&](const std::string& end_state, const std::string& reason) {
    safety_.stop(reason);
    res.end_state = end_state;
    res.reason = reason;
    if (params_.log_states) spdlog::info("push {}: {}", end_state, reason);
  };
  auto end = [&]() {
    summariseTimes(times_, res.timing_median, res.timing_p99);
    res.perception = source.perceptionCounts();
    for (SessionObserver* o : observers_) o->onEnd(res);
    return res;
  };

  try {
    // 1. Until robot and object are both seen (and the operator lets go),
    //    hold the robot still.
    //    A session that ends here never pushed: its summary says so, with
    //    the time it waited and the distance of the object last seen to the
    //    goal (NaN when never seen), not the zeros of a push of no length.
    double t_first = -1.0;
    std::optional<Vec2> object_seen;
    auto endWaiting = [&]() {
      const Vec2 goal = control_.goal ? control_.goal().value_or(params_.goal) : params_.goal;
      res.final_error_m = object_seen ? (*object_seen - goal).norm() : kNaN;
      res.waited_s = t_first < 0 ? 0.0 : st.t - t_first;
      return end();
    };
    for (;;) {
      if (!source.next(st)) {
        res.runtime_fault = true;
        finish("failed", "input ended before robot and object were seen: " + source.endReason());
        return endWaiting();
      }
      if (t_first < 0) t_first = st.t;
      if (st.object_ok) object_seen = st.true_object ? *st.true_object : st.object;
      const Twist2 sent = tick_.hold(st);
      TelemetryRow row = telemetryRow(st, nullptr, sent);
      notifyTick(st, nullptr, sent, nullptr, row);
      ++res.ticks;
      if (stopRequested()) {
        res.stopped_by_operator = true;
        finish("stopped", "operator stop");
        return endWaiting();
      }
      if (const auto f = fault()) {
        res.runtime_fault = true;
        finish("failed", *f);
        return endWaiting();
      }
      const bool holding = control_.holding && control_.holding();
      if (st.robot_ok && st.object_ok && !holding) break;
      if (!holding && st.t - t_first > params_.wait_timeout) {
        res.runtime_fault = true;
        finish("failed", std::string(st.robot_ok ? "" : "robot ") + (st.object_ok ? "" : "object ") +
                             "not seen within " + fmt::format("{:g}", params_.wait_timeout) + " s");
        return endWaiting();
      }
    }
    res.pushed = true;
    res.waited_s = st.t - t_first;

    // 2. Plan from where the object is.
    const Vec2 goal = control_.goal ? control_.goal().value_or(params_.goal) : params_.goal;
    const double object_radius = params_.object_radius.value_or(st.object_radius);
    if (params_.log_states)
      spdlog::info("object seen at ({:.2f}, {:.2f}), bounding radius {:.3f} m{}; robot at ({:.2f}, {:.2f})",
                 st.object.x(), st.object.y(), object_radius, params_.object_radius ? " (configured)" : "",
                 st.robot.x, st.robot.y);
    PlanInfo plan = plan_(st.object, goal, object_radius);
    // The corridor the push follows; a replan around movers replaces it
    // (the judge and the tick look at it through this one variable).
    Corridor corridor = plan.corridor;
    res.corridor_width_m = corridor.width();
    for (SessionObserver* o : observers_) o->onPlan(plan);
    controller_.reset(corridor, goal);
    tick_.setMonitor(params_.monitor, params_.robot_radius);
    tick_.setCorridor(&corridor);

    // 3. Push.
    PushJudge judge(corridor, params_.robot_radius, object_radius);
    const double t0 = st.t;
    std::string last_state;
    auto judgeTick = [&](const TickState& s) {
      const Vec2 robot_pos = s.true_robot ? s.true_robot->position() : s.robot.position();
      const Vec2 object_pos = s.true_object ? *s.true_object : s.object;
      judge.update(robot_pos, object_pos);
      res.final_error_m = (object_pos - goal).norm();
    };
    MoverWait wait(params_.monitor.stuck_timeout);
    std::string waiting;  // why the robot waits for a mover with no other way; empty otherwise
    for (;;) {
      const TickOutcome o = tick_.step(st, object_radius);
      const bool stuck = wait.update(st.t, o.monitor);
      if (!wait.stopped()) waiting.clear();
      if (stuck) {
        // Stopped for a mover for stuck_timeout: go round it where the map
        // leaves another way, otherwise wait (and look again later).
        std::vector<MovingObstacle> movers;
        for (const MovingObstacle& m : st.movers.movers)
          if (const auto now = robot_io::moverAt(m, st.t, params_.monitor)) movers.push_back(*now);
        std::optional<PlanInfo> next;
        if (replan_ && !movers.empty() && st.object_ok) next = replan_(st.object, goal, object_radius, movers);
        if (next) {
          plan = std::move(*next);
          corridor = plan.corridor;
          judge.newCorridor();
          ++res.replans;
          for (SessionObserver* obs : observers_) obs->onPlan(plan);
          controller_.reset(corridor, goal);
          wait.restart(st.t);
          waiting.clear();
          if (params_.log_states)
            spdlog::info("t={:.1f}s replanned around {}: the push resumes on a new corridor ({:.2f} m wide)",
                         st.t - t0, o.monitor.mover_id >= 0 ? fmt::format("mover {}", o.monitor.mover_id)
                                                            : std::string("the movers"),
                         corridor.width());
        } else if (waiting.empty()) {
          waiting = movers.empty() ? "waiting: " + o.monitor.reason
                                   : "waiting for the mover to leave (no other way): " + o.monitor.reason;
          // A warning: the operator's console lists it (its log shows warnings).
          if (params_.log_states) spdlog::warn("t={:.1f}s {}", st.t - t0, waiting);
        }
      }
      TelemetryRow row = telemetryRow(st, &o.out, o.sent, &o.monitor);
      // What the operator sees (console, log): a stop for a mover says so.
      control::SkillOutput shown = o.out;
      if (o.stale) {
        row.state = "stopped";
      } else if (o.monitor.verdict == robot_io::MonitorVerdict::Stop) {
        row.state = "held";
        shown.reason = waiting.empty() ? "stopped for a mover: " + o.monitor.reason : waiting;
      }
      res.min_mover_clearance_m = std::min(res.min_mover_clearance_m, o.monitor.clearance);
      notifyTick(st, &shown, o.sent, &corridor, row, &o.monitor);
      ++res.ticks;
      // Every change of state; without log_states (a room's pushes) at
      // debug level, so `--log-level debug` still tells why a push was held.
      if (row.state != last_state) {
        spdlog::log(params_.log_states ? spdlog::level::info : spdlog::level::debug, "t={:.1f}s state {}{}{}",
                    st.t - t0, row.state, shown.reason.empty() ? "" : ": ", shown.reason);
        last_state = row.state;
      }
      judgeTick(st);
      res.time_s = st.t - t0;

      if (stopRequested()) {
        res.stopped_by_operator = true;
        finish("stopped", "operator stop");
        break;
      }
      if (const auto f = fault()) {
        res.runtime_fault = true;
        finish("failed", *f);
        break;
      }
      if (o.out.state == control::PushState::Done) {
        finish("done", o.out.reason);
        break;
      }
      if (o.out.state == control::PushState::Failed) {
        // A dead camera loses the object too: blame the camera, not the push.
        const auto input_fault = source.inputFault();
        if (input_fault) res.runtime_fault = true;
        finish("failed", input_fault.value_or(o.out.reason));
        break;
      }
      if (st.t - t0 > params_.time_limit) {
        finish("failed", "time limit of " + fmt::format("{:g}", params_.time_limit) + " s");
        break;
      }
      if (!source.next(st)) {
        res.runtime_fault = !source.endIsNormal();
        finish(source.endIsNormal() ? "stopped" : "failed", source.endReason());
        break;
      }
    }
    tick_.setCorridor(nullptr);  // the corridor ends with this push
    // The judge's last look, once the world has come to rest (simulation).
    if (params_.settle_time > 0.0 && source.settle(params_.settle_time, st)) judgeTick(st);
    res.robot_path_m = judge.robotPath();
    res.object_path_m = judge.objectPath();
    res.corridor_violated = judge.violated();
    res.max_violation_m = judge.worstViolation();
    res.delivered = res.final_error_m <= params_.goal_tolerance;
    res.time_stopped_s = wait.timeStopped();
  } catch (...) {
    tick_.setCorridor(nullptr);
    safety_.stop("session aborted");  // the robot stops before any error is reported
    throw;
  }
  return end();
}

}  // namespace cp::pipeline
