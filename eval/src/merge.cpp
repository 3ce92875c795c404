#include "eval/merge.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <string>

#include "core/errors.hpp"
#include "eval/class_tally.hpp"
#include "eval/feasibility_tally.hpp"
#include "eval/oracle_controller.hpp"
#include "eval/exact_trials.hpp"
#include "eval/figures.hpp"
#include "eval/mover_tally.hpp"
#include "eval/object_figures.hpp"
#include "eval/report.hpp"
#include "eval/sweep.hpp"
#include "eval/sweep_cost.hpp"
#include "eval/sweep_record.hpp"
#include "eval/sweep_run.hpp"

namespace cp::eval {

namespace {

namespace fs = std::filesystem;

struct Shard {
  fs::path dir;
  SweepRecord record;
};

std::string shardName(int k, int n) { return "shard " + std::to_string(k) + "/" + std::to_string(n); }

/// Every shard of one sweep, complete, each once, by K.
std::vector<const Shard*> checkShards(const std::vector<Shard>& shards) {
  const Shard& first = shards.front();
  for (const Shard& s : shards) {
    const std::string diff = sweepDifference(s.record, first.record);
    if (!diff.empty())
      throw InputError((s.dir / "sweep.yaml").string() + ": not the sweep of " + (first.dir / "sweep.yaml").string() +
                       " (" + diff + ")");
  }
  const int n = first.record.options.shard_count;
  std::vector<const Shard*> by_k(static_cast<std::size_t>(n), nullptr);
  for (const Shard& s : shards) {
    const int k = s.record.options.shard_index;
    const Shard*& slot = by_k[static_cast<std::size_t>(k - 1)];
    if (slot)
      throw InputError(s.dir.string() + ": " + shardName(k, n) + " given twice (also " + slot->dir.string() + ")");
    slot = &s;
  }
  for (int k = 1; k <= n; ++k)
    if (!by_k[static_cast<std::size_t>(k - 1)])
      throw InputError(shardName(k, n) + " missing: none of the " + std::to_string(shards.size()) +
                       " folders given holds it");
  for (const Shard& s : shards)
    if (!s.record.complete || s.record.trials_done != s.record.shard_trials)
      throw InputError(s.dir.string() + ": " + shardName(s.record.options.shard_index, n) +
                       " is incomplete (sweep.yaml: complete: " + (s.record.complete ? "true" : "false") + ", " +
                       std::to_string(s.record.trials_done) + " of " + std::to_string(s.record.shard_trials) +
                       " trials): run it again");
  return by_k;
}

/// Two files per shard stay open while the rows are interleaved.
void allowOpenFiles(std::size_t shards) {
  rlimit lim{};
  if (getrlimit(RLIMIT_NOFILE, &lim) != 0) return;
  const rlim_t need = static_cast<rlim_t>(2 * shards + 64);
  if (lim.rlim_cur >= need) return;
  lim.rlim_cur = std::min(need, lim.rlim_max);
  setrlimit(RLIMIT_NOFILE, &lim);
  if (lim.rlim_cur < need)
    throw InputError("eval merge: " + std::to_string(shards) + " shards need " + std::to_string(need) +
                     " open files, the limit is " + std::to_string(lim.rlim_max) + " (ulimit -n)");
}

/// The controller and seed columns of a trials.csv row (the 1st and the 6th).
bool rowIs(const std::string& row, const TrialSpec& spec) {
  std::size_t pos = 0;
  std::vector<std::string> fields;
  while (fields.size() < 6) {
    const std::size_t comma = row.find(',', pos);
    if (comma == std::string::npos) return false;
    fields.push_back(row.substr(pos, comma - pos));
    pos = comma + 1;
  }
  return fields[0] == spec.controller && fields[1] == spec.path && fields[3] == spec.object &&
         fields[5] == std::to_string(spec.seed);
}

struct ShardRows {
  fs::path csv_file;
  std::ifstream csv;
  std::unique_ptr<ExactTrialsReader> exact;
  std::uint64_t rows = 0;
};

}  // namespace

MergeOutcome mergeShards(const MergeOptions& o) {
  if (o.shards.empty()) throw InputError("eval merge: no shard folders given");
  std::vector<Shard> shards;
  for (const fs::path& dir : o.shards) {
    std::error_code ec;
    if (fs::exists(o.out) && fs::equivalent(o.out, dir, ec))
      throw InputError("eval merge: OUT " + o.out.string() + " is one of the shard folders");
    shards.push_back({dir, readSweepRecord(dir / "sweep.yaml")});
  }
  const std::vector<const Shard*> by_k = checkShards(shards);
  const SweepRecord& first = by_k.front()->record;
  const int n = first.options.shard_count;

  // The whole sweep, rebuilt from the record and the config the shards ran with.
  SweepOptions whole = wholeSweepOptions(first);
  if (!first.config_hash.empty()) {
    whole.config = (by_k.front()->dir / "sweep_config.yaml").string();
    if (fileHash(whole.config) != first.config_hash)
      throw InputError(whole.config + ": not the config the shards ran with (hash " + fileHash(whole.config) +
                       ", sweep.yaml: " + first.config_hash + ")");
  }
  const Sweep sweep = prepareSweep(whole);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw InputError("eval merge: cannot create " + o.out.string() + ": " + ec.message());
  writeDrawnObjects(sweep.chosen, o.out);
  copySweepConfig(sweep, o.out);
  SweepRecord merged = sweepRecordOf(sweep, o.out / "objects.yaml");
  if (merged.objects_hash != first.objects_hash)
    throw InputError("eval merge: the object set (" + (whole.objects_file.empty() ? whole.objects : whole.objects_file) +
                     ") is not the one the shards ran with (hash " + merged.objects_hash + ", sweep.yaml: " +
                     first.objects_hash + ")");
  const TrialPlan plan = sweep.plan();
  if (plan.size() != first.sweep_trials)
    throw InputError("eval merge: the rebuilt sweep has " + std::to_string(plan.size()) + " trials, sweep.yaml " +
                     std::to_string(first.sweep_trials));

  allowOpenFiles(by_k.size());
  std::vector<ShardRows> rows(by_k.size());
  std::string header;
  for (std::size_t k = 0; k < by_k.size(); ++k) {
    rows[k].csv_file = by_k[k]->dir / "trials.csv";
    rows[k].csv.open(rows[k].csv_file);
    std::string h;
    if (!rows[k].csv || !std::getline(rows[k].csv, h)) throw InputError(rows[k].csv_file.string() + ": missing or empty");
    if (k == 0) header = h;
    if (h != header)
      throw InputError(rows[k].csv_file.string() + ": its header is not " + rows[0].csv_file.string() + "'s");
    rows[k].exact = std::make_unique<ExactTrialsReader>(by_k[k]->dir / "trials_exact.csv");
  }
  std::ofstream csv(o.out / "trials.csv");
  if (!(csv << header << '\n')) throw InputError((o.out / "trials.csv").string() + ": cannot write");
  ExactTrialsWriter exact(o.out / "trials_exact.csv");
  EvalTally tally;
  ClassTally class_tally(sweep.objects);
  // The oracle's reference: only a sweep that runs it joins its trials (a few bytes per trial).
  const bool with_oracle = runsOracle(sweep.protocol.controllers);
  FeasibilityTally feasibility;
  ObjectTally object_tally(sweep.objects);
  MoverTally mover_tally;
  const double cpu0 = processCpuSeconds();
  std::string line;
  for (std::uint64_t g = 0; g < plan.size(); ++g) {
    ShardRows& s = rows[static_cast<std::size_t>(g % static_cast<std::uint64_t>(n))];
    TrialResult r;
    r.spec = plan.at(g);
    if (!std::getline(s.csv, line) || !s.exact->next(r))
      throw InputError(s.csv_file.parent_path().string() + ": trials.csv or trials_exact.csv ends after " +
                       std::to_string(s.rows) + " rows (sweep.yaml: " +
                       std::to_string(by_k[g % static_cast<std::uint64_t>(n)]->record.shard_trials) + ")");
    if (!rowIs(line, r.spec))
      throw InputError(s.csv_file.string() + ": row " + std::to_string(s.rows + 1) + " is not trial " +
                       std::to_string(r.spec.trial) + " of " + r.spec.controller + ", " + r.spec.path + ", " +
                       r.spec.object + " (seed " + std::to_string(r.spec.seed) + ")");
    ++s.rows;
    csv << line << '\n';
    exact.append(r);
    tally.add(r);
    class_tally.add(r);
    if (with_oracle) feasibility.add(r);
    object_tally.add(r);
    mover_tally.add(r);
  }
  TrialResult extra;
  for (ShardRows& s : rows)
    if (std::getline(s.csv, line) || s.exact->next(extra))
      throw InputError(s.csv_file.parent_path().string() + ": more rows than its sweep.yaml's " +
                       std::to_string(s.rows));
  if (!csv.flush()) throw RuntimeFault((o.out / "trials.csv").string() + ": cannot write (disk full?)");
  SummaryOptions summary = sweepSummaryOptions(sweep, class_tally, plan.size());
  summary.sections = mover_tally.markdown() + feasibility.markdown() + summary.sections;
  writeSummary(tally, o.out / "summary.md", summary);
  if (o.figures) {
    writeEvalFigures(plan, tally, sweep.objects, sweep.trial, o.out);
    object_tally.writeFigures(o.out);
  }

  MergeOutcome out;
  out.trials = plan.size();
  out.shards = n;
  for (const Shard* s : by_k) {
    out.cpu_seconds += s->record.cpu_seconds;
    merged.wall_seconds = std::max(merged.wall_seconds, s->record.wall_seconds);
  }
  merged.cpu_seconds = out.cpu_seconds;
  merged.figures_cpu_seconds = processCpuSeconds() - cpu0;
  merged.complete = true;
  merged.trials_done = plan.size();
  writeSweepRecord(merged, o.out);
  return out;
}

}  // namespace cp::eval
