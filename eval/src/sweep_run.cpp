#include "eval/sweep_run.hpp"

#include "eval/mover_tally.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "core/errors.hpp"
#include "eval/batch.hpp"
#include "eval/class_tally.hpp"
#include "eval/feasibility_tally.hpp"
#include "eval/oracle_controller.hpp"
#include "eval/exact_trials.hpp"
#include "eval/figures.hpp"
#include "eval/object_figures.hpp"
#include "eval/report.hpp"
#include "eval/sweep_cost.hpp"
#include "eval/sweep_record.hpp"

namespace cp::eval {

void copySweepConfig(const Sweep& sweep, const std::filesystem::path& out) {
  if (sweep.options.config.empty()) return;
  const std::filesystem::path copy = out / "sweep_config.yaml";
  std::error_code ec;
  if (std::filesystem::exists(copy) && std::filesystem::equivalent(sweep.options.config, copy, ec)) return;
  std::filesystem::copy_file(sweep.options.config, copy, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) throw RuntimeFault(copy.string() + ": cannot copy " + sweep.options.config + ": " + ec.message());
}

std::string runSweep(const Sweep& sweep, const std::filesystem::path& out, const SweepRunOptions& run) {
  const TrialPlan plan = sweep.plan();
  // A reused folder's record of an earlier sweep goes first: until the new
  // one is written, nothing there may claim to be complete.
  std::error_code stale;
  std::filesystem::remove(out / "sweep.yaml", stale);
  // The drawn set as drawn (before the config's object overrides, which a
  // rerun with the same --config applies again), once the options passed.
  writeDrawnObjects(sweep.chosen, out);
  if (sweep.chosen.drawn)
    spdlog::info("eval: drew {} objects (object seed {}), wrote {}", sweep.chosen.count, sweep.chosen.seed,
                 (out / "objects.yaml").string());
  copySweepConfig(sweep, out);
  SweepRecord record = sweepRecordOf(sweep, out / "objects.yaml");
  writeSweepRecord(record, out);
  const TrialConfig& cfg = sweep.trial;
  spdlog::info("eval: {} controllers, protocol {}, {} jobs, shard {}/{}", sweep.protocol.controllers.size(),
               sweep.preset.name, run.jobs, sweep.protocol.shard_index, sweep.protocol.shard_count);
  spdlog::info("eval: {}", costEstimateText(plan.size(), cfg));
  if (sweep.protocol.shard_count > 1)
    spdlog::info("eval: the whole sweep: {}", costEstimateText(record.sweep_trials, cfg));

  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuSeconds();
  // Every trial's safety layer says why it stopped: not worth a line each.
  const auto level = spdlog::get_level();
  if (level < spdlog::level::warn) spdlog::set_level(spdlog::level::warn);
  // Each trial goes to trials.csv, trials_exact.csv (flushed) and the tallies as it finishes.
  TrialsCsvWriter csv(out / "trials.csv");
  ExactTrialsWriter exact(out / "trials_exact.csv");
  EvalTally tally;
  ClassTally class_tally(sweep.objects);
  // The oracle's reference: only a sweep that runs it joins its trials (a few bytes per trial).
  const bool with_oracle = runsOracle(sweep.protocol.controllers);
  FeasibilityTally feasibility;
  ObjectTally object_tally(sweep.objects);
  MoverTally mover_tally;
  streamBatch(
      plan, sweep.objects, cfg, run.jobs,
      [&](const TrialResult& r) {
        csv.append(r);
        exact.append(r);
        tally.add(r);
        class_tally.add(r);
        if (with_oracle) feasibility.add(r);
        object_tally.add(r);
        mover_tally.add(r);
      },
      stderrProgressBar());
  spdlog::set_level(level);
  record.cpu_seconds = processCpuSeconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double sim_time = tally.simulatedSeconds();
  spdlog::info("eval: {:.1f} s wall for {:.0f} s simulated ({:.0f}x real time over {} jobs)", wall, sim_time,
               wall > 0 ? sim_time / wall : 0.0, run.jobs);
  spdlog::info("eval: measured {:.1f} CPU-s for {} trials ({:.3g} CPU-s per trial; estimated {:.3g})",
               record.cpu_seconds, plan.size(), plan.size() ? record.cpu_seconds / plan.size() : 0.0,
               cpuSecondsPerTrial(cfg));
  SummaryOptions summary = sweepSummaryOptions(sweep, class_tally, plan.size());
  summary.sections = mover_tally.markdown() + feasibility.markdown() + summary.sections;
  writeSummary(tally, out / "summary.md", summary);
  if (run.figures) {
    const double cpu_figures = processCpuSeconds();
    writeEvalFigures(plan, tally, sweep.objects, cfg, out);
    object_tally.writeFigures(out);
    record.figures_cpu_seconds = processCpuSeconds() - cpu_figures;
  }
  record.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record.complete = true;
  record.trials_done = plan.size();
  writeSweepRecord(record, out);
  spdlog::info("eval: wrote {}", out.string());
  return summaryMarkdown(tally, summary);
}

}  // namespace cp::eval
