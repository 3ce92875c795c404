#include "push_session.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include <fstream>

#include "core/errors.hpp"
#include "core/telemetry.hpp"
#include "eval/push_metrics.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/plan_io.hpp"
#include "plots/activation_figure.hpp"
#include "plots/signals_figure.hpp"
#include "plots/trajectory_figure.hpp"
#include "video_file.hpp"

namespace cp::app {

namespace {

TelemetryRow rowOf(const TickState& st) {
  TelemetryRow row;
  row.t = st.t;
  if (st.robot_ok) row.robot_x = st.robot.x, row.robot_y = st.robot.y, row.robot_yaw = st.robot.yaw;
  if (st.object_ok) row.object_x = st.object.x(), row.object_y = st.object.y(), row.object_r = st.object_radius;
  return row;
}

}  // namespace

PushSession::PushSession(const SessionParams& params, const OccupancyGrid& map, planning::Planner& planner,
                         control::PushController& controller, robot_io::SafetyLayer& safety,
                         std::filesystem::path out_dir)
    : params_(params), map_(map), planner_(planner), controller_(controller), safety_(safety),
      out_(std::move(out_dir)) {}

SessionResult PushSession::run(StateSource& source) {
  SessionResult res;
  TelemetryWriter telemetry(out_ / "telemetry.csv");
  std::vector<TelemetryRow> trace;
  // overlay.mp4, or overlay.avi (MJPG) where no MP4 encoder exists.
  VideoFile video(out_, {{"overlay.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v')},
                         {"overlay.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}},
                  30.0, /*with_stamps=*/false, params_.realtime ? WhenBehind::Drop : WhenBehind::Wait);
  TickState st;
  auto stopRequested = [&] { return stop_request_ && stop_request_(); };
  auto show = [&](const Corridor* corridor, const control::SkillOutput* out) {
    if (st.frame.empty()) return true;
    if (overlay_) overlay_(st.frame, corridor, st, out);
    if (params_.record_video) video.write(st.frame);
    return viewer_ ? viewer_(st.frame) : true;
  };
  auto finish = [&](const std::string& end_state, const std::string& reason) {
    safety_.stop(reason);
    res.end_state = end_state;
    res.reason = reason;
    spdlog::info("push {}: {}", end_state, reason);
  };

  // 1. Until robot and object are both seen, hold the robot still.
  double t_first = -1.0;
  for (;;) {
    if (!source.next(st)) {
      res.runtime_fault = true;
      finish("failed", "input ended before robot and object were seen: " + source.endReason());
      writeSummaryJson(res, out_ / "summary.json");
      return res;
    }
    if (t_first < 0) t_first = st.t;
    safety_.apply(Twist2{}, st.t, st.robot_age);
    TelemetryRow row = rowOf(st);
    row.cmd_vx = row.cmd_vy = row.cmd_wz = 0.0;
    row.state = "approach";
    telemetry.write(row);
    if (!show(nullptr, nullptr) || stopRequested()) {
      res.stopped_by_operator = true;
      finish("stopped", "operator stop");
      writeSummaryJson(res, out_ / "summary.json");
      return res;
    }
    if (st.robot_ok && st.object_ok) break;
    if (fault_check_) {
      if (const auto fault = fault_check_()) {
        res.runtime_fault = true;
        finish("failed", *fault);
        writeSummaryJson(res, out_ / "summary.json");
        return res;
      }
    }
    if (st.t - t_first > params_.wait_timeout) {
      res.runtime_fault = true;
      finish("failed", std::string(st.robot_ok ? "" : "robot ") + (st.object_ok ? "" : "object ") +
                           "not seen within " + std::to_string(params_.wait_timeout) + " s");
      writeSummaryJson(res, out_ / "summary.json");
      return res;
    }
  }

  // 2. Plan from where the object is, build the corridor.
  const double object_radius = params_.object_radius.value_or(st.object_radius);
  spdlog::info("object seen at ({:.2f}, {:.2f}), bounding radius {:.3f} m{}; robot at ({:.2f}, {:.2f})",
               st.object.x(), st.object.y(), object_radius, params_.object_radius ? " (configured)" : "",
               st.robot.x, st.robot.y);
  planning::PlanResult plan;
  Corridor corridor;
  try {
    plan = planner_.plan(st.object, params_.goal, object_radius);
    planning::CorridorOptions opts;
    opts.mode = planning::parseWidthMode(params_.width_mode, "width_mode");
    opts.max_width = params_.max_width;
    corridor = planning::buildCorridor(plan, params_.robot_radius, object_radius, opts);
  } catch (...) {
    safety_.stop("planning failed");  // the robot stops before any error is reported
    throw;
  }
  res.corridor_width_m = corridor.width();
  spdlog::info("planned {:.2f} m with {} in {:.0f} ms; corridor width {:.2f} m, zeta {:.2f}", plan.path.length(),
               plan.algorithm, plan.planning_time_s * 1e3, corridor.width(), corridor.zeta());
  planning::writePathCsv(out_ / "path.csv", plan);
  planning::writeCorridorJson(out_ / "corridor.json", corridor, plan);
  controller_.reset(corridor, params_.goal);

  // 3. Push.
  eval::PushMetrics metrics;
  const double t0 = st.t;
  control::SkillOutput out;
  std::string last_state;
  for (;;) {
    control::SkillInput in;
    in.t = st.t;
    in.robot = st.robot;
    in.object = st.object;
    in.object_radius = object_radius;
    in.object_visible = st.object_ok && st.object_age < params_.stale_timeout;
    out = controller_.step(in);
    const double age = std::max(st.robot_age, st.object_age);
    const Twist2 sent = safety_.apply(out.cmd, st.t, age);

    TelemetryRow row = rowOf(st);
    control::fillTelemetry(out, row);
    row.cmd_vx = sent.vx, row.cmd_vy = sent.vy, row.cmd_wz = sent.wz;
    if (safety_.lastVerdict() == robot_io::SafetyVerdict::StaleState) row.state = "stopped";
    telemetry.write(row);
    trace.push_back(row);
    if (row.state != last_state) {
      spdlog::info("t={:.1f}s state {}{}{}", st.t - t0, row.state, out.reason.empty() ? "" : ": ", out.reason);
      last_state = row.state;
    }
    const Vec2 robot_pos = st.true_robot ? st.true_robot->position() : st.robot.position();
    const Vec2 object_pos = st.true_object ? *st.true_object : st.object;
    metrics.update(corridor, robot_pos, params_.robot_radius, object_pos, object_radius);
    res.final_error_m = (object_pos - params_.goal).norm();

    if (!show(&corridor, &out) || stopRequested()) {
      res.stopped_by_operator = true;
      finish("stopped", "operator stop");
      break;
    }
    if (fault_check_) {
      if (const auto fault = fault_check_()) {
        res.runtime_fault = true;
        finish("failed", *fault);
        break;
      }
    }
    if (out.state == control::PushState::Done) {
      finish("done", out.reason);
      break;
    }
    if (out.state == control::PushState::Failed) {
      finish("failed", out.reason);
      break;
    }
    if (st.t - t0 > params_.time_limit) {
      finish("failed", "time limit of " + std::to_string(params_.time_limit) + " s");
      break;
    }
    if (!source.next(st)) {
      res.runtime_fault = !input_end_normal_;
      finish(input_end_normal_ ? "stopped" : "failed", source.endReason());
      break;
    }
  }
  res.time_s = st.t - t0;
  res.robot_path_m = metrics.robotPath();
  res.object_path_m = metrics.objectPath();
  res.corridor_violated = metrics.violated();
  res.delivered = res.final_error_m <= params_.goal_tolerance;

  writeSummaryJson(res, out_ / "summary.json");
  plots::writeTrajectoryFigure(out_ / "trajectory", map_, corridor, trace, params_.goal);
  plots::writeSignalsFigure(out_ / "signals", trace);
  plots::writeActivationFigure(out_ / "activation", trace);
  return res;
}

void writeSummaryJson(const SessionResult& r, const std::filesystem::path& file) {
  nlohmann::json j = {{"delivered", r.delivered},
                      {"corridor_violated", r.corridor_violated},
                      {"time_s", r.time_s},
                      {"robot_path_m", r.robot_path_m},
                      {"object_path_m", r.object_path_m},
                      {"final_error_m", r.final_error_m},
                      {"corridor_width_m", r.corridor_width_m},
                      {"end_state", r.end_state},
                      {"reason", r.reason},
                      {"stopped_by_operator", r.stopped_by_operator},
                      {"runtime_fault", r.runtime_fault}};
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(file.string() + ": cannot write");
    out << j.dump(2) << "\n";
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace cp::app
