#include "pipeline/push_outputs.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <string>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "planning/plan_io.hpp"
#include "plots/activation_figure.hpp"
#include "plots/signals_figure.hpp"
#include "plots/trajectory_figure.hpp"

namespace cp::pipeline {

namespace {

nlohmann::json timesJson(const StageTimes& t) {
  auto v = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"detect_ms", v(t.detect_ms)}, {"estimate_ms", v(t.estimate_ms)}, {"skill_ms", v(t.skill_ms)},
          {"send_ms", v(t.send_ms)}};
}

nlohmann::json perceptionJson(const std::optional<PerceptionCounts>& p) {
  if (!p) return nullptr;  // no camera in the loop
  return {{"frames", p->frames},
          {"frames_dropped", p->frames_dropped},
          {"detections_accepted", p->detections_accepted},
          {"detections_rejected", p->detectionsRejected()},
          {"rejected_by",
           {{"low_margin", p->low_margin},
            {"hamming", p->hamming},
            {"unknown_id", p->unknown_id},
            {"wrong_size", p->wrong_size},
            {"wrong_height", p->wrong_height}}}};
}

}  // namespace

PushOutputs::PushOutputs(std::filesystem::path dir, double v_max)
    : dir_(std::move(dir)), v_max_(v_max), telemetry_(dir_ / "telemetry.csv") {}

void clearPushOutputs(const std::filesystem::path& dir) {
  // A run into a reused --out must not leave the last run's files claiming
  // what this one did not do (a stale summary.json saying "delivered").
  static const char* const kOutputs[] = {
      "telemetry.csv", "summary.json", "summary.json.tmp", "path.csv", "corridor.json", "overlay.mp4", "overlay.avi",
      "camera.mkv", "camera.mkv.timestamps", "camera.avi", "camera.avi.timestamps", "camera_onboard.mkv",
      "camera_onboard.mkv.timestamps", "camera_onboard.avi", "camera_onboard.avi.timestamps", "recording.yaml",
      "odometry.csv", "background.png",
      "trajectory.png", "trajectory.svg", "signals.png", "signals.svg", "activation.png", "activation.svg"};
  for (const char* f : kOutputs) {
    std::error_code ec;
    std::filesystem::remove(dir / f, ec);
  }
}

void PushOutputs::onPlan(const PlanInfo& plan) {
  plan_ = plan;
  if (plan.plan) {
    planning::writePathCsv(dir_ / "path.csv", *plan.plan);
    planning::writeCorridorJson(dir_ / "corridor.json", plan.corridor, *plan.plan);
  }
}

void PushOutputs::onTick(const TickRecord& tick) {
  telemetry_.write(tick.row);
  last_row_ = tick.row;
  if (tick.out) trace_.push_back(tick.row);
}

void PushOutputs::onEnd(const SessionResult& result) {
  if (last_row_) {
    // The session ends with the robot stopped (SafetyLayer::stop): the last
    // row says so, at the time of the last tick, with no stage timings.
    TelemetryRow stop = *last_row_;
    stop.cmd_vx = stop.cmd_vy = stop.cmd_wz = 0.0;
    stop.state = result.end_state == "done" ? "done" : result.end_state == "failed" ? "failed" : "stopped";
    stop.t_detect_ms = stop.t_estimate_ms = stop.t_skill_ms = stop.t_send_ms = kNaN;
    telemetry_.write(stop);
  }
  writeSummaryJson(result, dir_ / "summary.json");
  if (!plan_) return;
  if (plan_->map) plots::writeTrajectoryFigure(dir_ / "trajectory", *plan_->map, plan_->corridor, trace_, plan_->goal);
  plots::SignalsOptions signals;
  signals.title = "push " + result.end_state + (result.reason.empty() ? "" : " (" + result.reason + ")");
  signals.v_max = v_max_;
  plots::writeSignalsFigure(dir_ / "signals", trace_, signals);
  plots::writeActivationFigure(dir_ / "activation", trace_);
}

nlohmann::json summaryJson(const SessionResult& r) {
  return {{"delivered", r.delivered},
          {"pushed", r.pushed},
          {"waited_s", r.waited_s},
          {"corridor_violated", r.corridor_violated},
          {"time_s", r.time_s},
          {"robot_path_m", r.robot_path_m},
          {"object_path_m", r.object_path_m},
          {"final_error_m", r.final_error_m},
          {"corridor_width_m", r.corridor_width_m},
          {"end_state", r.end_state},
          {"reason", r.reason},
          {"stopped_by_operator", r.stopped_by_operator},
          {"runtime_fault", r.runtime_fault},
          {"ticks", r.ticks},
          {"timing_median", timesJson(r.timing_median)},
          {"timing_p99", timesJson(r.timing_p99)},
          {"perception", perceptionJson(r.perception)}};
}

void writeSummaryJson(const SessionResult& r, const std::filesystem::path& file) {
  const nlohmann::json j = summaryJson(r);
  try {
    writeFileAtomically(file, j.dump(2) + "\n");
  } catch (const InputError& e) {
    // Written when the push has ended: the folder was writable at its
    // start, so a failure now is the machine's (a full disk), not bad input.
    throw RuntimeFault(e.what());
  }
}

std::string outcomeText(const SessionResult& r) {
  if (r.pushed) return fmt::format("final error {:.3f} m", r.final_error_m);
  return fmt::format("no push (ended after {:.1f} s of waiting), the object {}", r.waited_s,
                     std::isfinite(r.final_error_m) ? fmt::format("{:.2f} m from the goal", r.final_error_m)
                                                    : std::string("never seen"));
}

}  // namespace cp::pipeline
