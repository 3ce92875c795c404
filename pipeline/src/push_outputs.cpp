#include "pipeline/push_outputs.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fstream>

#include "core/errors.hpp"
#include "eval/canvas.hpp"
#include "eval/figures.hpp"
#include "planning/plan_io.hpp"
#include "planning/plan_render.hpp"

namespace cp::pipeline {

namespace {

nlohmann::json timesJson(const StageTimes& t) {
  auto v = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"detect_ms", v(t.detect_ms)}, {"estimate_ms", v(t.estimate_ms)}, {"skill_ms", v(t.skill_ms)},
          {"send_ms", v(t.send_ms)}};
}

}  // namespace

PushOutputs::PushOutputs(std::filesystem::path dir) : dir_(std::move(dir)), telemetry_(dir_ / "telemetry.csv") {}

void PushOutputs::onPlan(const PlanInfo& plan) {
  plan_ = plan;
  if (plan.plan) {
    planning::writePathCsv(dir_ / "path.csv", *plan.plan);
    planning::writeCorridorJson(dir_ / "corridor.json", plan.corridor, *plan.plan);
  }
}

void PushOutputs::onTick(const TickRecord& tick) {
  telemetry_.write(tick.row);
  if (tick.out) trace_.push_back(tick.row);
}

void PushOutputs::onEnd(const SessionResult& result) {
  writeSummaryJson(result, dir_ / "summary.json");
  if (!plan_) return;
  planning::RenderOptions ro;
  for (const auto& r : trace_) {
    ro.robot_trajectory.emplace_back(r.robot_x, r.robot_y);
    ro.object_trajectory.emplace_back(r.object_x, r.object_y);
    if (std::isfinite(r.target_x)) ro.target_points.emplace_back(r.target_x, r.target_y);
  }
  ro.goal = plan_->goal;
  ro.draw_robot_radius = true;
  if (plan_->map) eval::writePng(planning::renderPlan(*plan_->map, plan_->corridor, ro), (dir_ / "trajectory.png").string());
  eval::writePng(eval::signalsFigure(trace_, "push"), (dir_ / "signals.png").string());
  eval::writePng(eval::activationFigure(trace_), (dir_ / "activation.png").string());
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
                      {"runtime_fault", r.runtime_fault},
                      {"ticks", r.ticks},
                      {"timing_median", timesJson(r.timing_median)},
                      {"timing_p99", timesJson(r.timing_p99)}};
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    out.flush();
    if (!out) throw RuntimeFault(file.string() + ": cannot write (disk full?)");
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace cp::pipeline
