// eval merge: the shards of one sweep (run with runSweep, as `eval --shard
// K/N` runs them) put together give the whole sweep's trials.csv byte for
// byte, its summary.md and its figures; a shard missing, given twice,
// incomplete or of another sweep is refused, naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "eval/merge.hpp"
#include "eval/sweep.hpp"
#include "eval/sweep_record.hpp"
#include "eval/sweep_run.hpp"
#include "fresh_dir.hpp"
#include "shared_dir.hpp"

using namespace cp;
using namespace cp::eval;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Cheap (noisy sensing, 0.08 CPU-s a trial) but with every figure: two
/// paths (the sine draws Fig. 6-9), two widths, two controllers, two objects,
/// 3 trials: 48 trials, 12 per shard of 4.
SweepOptions smallSweep() {
  SweepOptions o;
  o.controllers = {"ours", "paper"};
  o.paths = {"straight", "sine"};
  o.widths = {1.8, 1.4};
  o.objects = "small_cylinder,large_box";
  o.trials = 3;
  o.seed = 7;
  o.sensing = "noisy";
  o.time_limit = 60.0;
  return o;
}

fs::path runShard(SweepOptions o, int k, int n, const fs::path& dir, bool figures) {
  o.shard_index = k;
  o.shard_count = n;
  fs::create_directories(dir);
  SweepRunOptions run;
  run.jobs = 2;
  run.figures = figures;
  runSweep(prepareSweep(o), dir, run);
  return dir;
}

/// The whole sweep and its 4 shards, run once for every test of this file
/// and, as ctest runs each test in a process of its own, once for all of
/// those processes (shared_dir.hpp: 6 processes each ran the 96 trials,
/// 15-19 s each on the shared 2-core machine). They are only read; what a
/// test writes (merges, altered copies of a shard) goes to its own `root_`.
class Merge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(cp::test::freshDir("eval_merge"));
    sweeps_ = new fs::path(cp::test::sharedDir("eval_merge_sweeps", "smallSweep", [](const fs::path& dir) {
      runShard(smallSweep(), 1, 1, dir / "whole", true);
      for (int k = 1; k <= 4; ++k) runShard(smallSweep(), k, 4, dir / ("shard" + std::to_string(k)), false);
    }));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete sweeps_;
  }
  static fs::path whole() { return *sweeps_ / "whole"; }
  static fs::path shard(int k) { return *sweeps_ / ("shard" + std::to_string(k)); }
  static std::vector<fs::path> allShards() { return {shard(3), shard(1), shard(4), shard(2)}; }
  static fs::path* root_;
  static fs::path* sweeps_;
};
fs::path* Merge::root_ = nullptr;
fs::path* Merge::sweeps_ = nullptr;

/// A trace without its per-stage timing columns (t_*_ms: wall-clock time of
/// the run, the one thing two runs of a trial do not share).
std::string withoutTimings(const std::string& trace) {
  std::istringstream in(trace);
  std::string line, out;
  std::size_t keep = 0;  // the columns before t_detect_ms
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (keep == 0) keep = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), "t_detect_ms") - cells.begin());
    for (std::size_t i = 0; i < std::min(keep, cells.size()); ++i) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

/// Every file of a folder but sweep.yaml (whose host, times and paths differ).
std::set<std::string> outputsOf(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "sweep.yaml") names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST_F(Merge, FourShardsGiveTheWholeSweepsTrialsSummaryAndFigures) {
  const fs::path merged = *root_ / "merged";
  MergeOptions m;
  m.out = merged;
  m.shards = allShards();  // in any order
  const MergeOutcome r = mergeShards(m);
  EXPECT_EQ(r.trials, 48u);
  EXPECT_EQ(r.shards, 4);
  const fs::path whole = Merge::whole();
  const std::string csv = slurp(whole / "trials.csv");
  ASSERT_EQ(std::count(csv.begin(), csv.end(), '\n'), 49);
  // A shard's rows are every 4th trial: the merge interleaves them back.
  EXPECT_NE(slurp(shard(1) / "trials.csv"), csv);
  EXPECT_EQ(slurp(merged / "trials.csv"), csv);
  EXPECT_EQ(slurp(merged / "trials_exact.csv"), slurp(whole / "trials_exact.csv"));
  EXPECT_EQ(slurp(merged / "summary.md"), slurp(whole / "summary.md"));
  EXPECT_NE(slurp(whole / "summary.md").find("## Cost"), std::string::npos);
  // Every figure, and the example traces byte for byte.
  EXPECT_EQ(outputsOf(merged), outputsOf(whole));
  EXPECT_TRUE(fs::exists(merged / "compensation.png"));
  for (const std::string& name : outputsOf(whole)) {
    if (name.rfind("trace_", 0) == 0) {
      EXPECT_EQ(withoutTimings(slurp(merged / name)), withoutTimings(slurp(whole / name))) << name;
    } else {
      EXPECT_EQ(slurp(merged / name), slurp(whole / name)) << name;  // the figures, drawn from the same trials
    }
  }
  // The merged folder is a complete shard 1/1 of the same sweep.
  const SweepRecord rec = readSweepRecord(merged / "sweep.yaml");
  EXPECT_TRUE(rec.complete);
  EXPECT_EQ(rec.trials_done, 48u);
  EXPECT_EQ(rec.options.shard_count, 1);
  EXPECT_EQ(sweepDifference(rec, readSweepRecord(whole / "sweep.yaml")), "");
  EXPECT_GT(rec.cpu_seconds, 0.0);
}

TEST_F(Merge, RefusesAMissingShardNamingIt) {
  MergeOptions m;
  m.out = *root_ / "missing";
  m.shards = {shard(1), shard(2), shard(4)};
  const std::string msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find("shard 3/4 missing"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(m.out / "trials.csv"));
}

TEST_F(Merge, RefusesAShardGivenTwiceNamingIt) {
  MergeOptions m;
  m.out = *root_ / "twice";
  m.shards = {shard(1), shard(2), shard(3), shard(4), shard(2)};
  const std::string msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find("shard 2/4 given twice"), std::string::npos) << msg;
  EXPECT_NE(msg.find(shard(2).string()), std::string::npos) << msg;
}

TEST_F(Merge, RefusesAnIncompleteShardNamingIt) {
  // A shard killed mid-sweep: its sweep.yaml still says complete: false.
  const fs::path killed = *root_ / "killed";
  fs::copy(shard(2), killed);
  std::string y = slurp(killed / "sweep.yaml");
  y = std::regex_replace(y, std::regex("complete: true"), "complete: false");
  std::ofstream(killed / "sweep.yaml") << y;
  MergeOptions m;
  m.out = *root_ / "incomplete";
  m.shards = {shard(1), killed, shard(3), shard(4)};
  std::string msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find(killed.string() + ": shard 2/4 is incomplete"), std::string::npos) << msg;

  // Complete by its record, but a row short in trials.csv.
  const fs::path cut = *root_ / "cut";
  fs::copy(shard(3), cut);
  std::string csv = slurp(cut / "trials.csv");
  csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
  std::ofstream(cut / "trials.csv") << csv;
  m.shards = {shard(1), shard(2), cut, shard(4)};
  msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find(cut.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("ends after 11 rows"), std::string::npos) << msg;
}

TEST_F(Merge, RefusesAShardOfAnotherSweepNamingItAndTheKey) {
  SweepOptions other = smallSweep();
  other.seed = 8;
  other.time_limit = 5.0;  // cheap: the shard's trials only have to exist
  const fs::path foreign = runShard(other, 4, 4, *root_ / "foreign", false);
  MergeOptions m;
  m.out = *root_ / "foreign_merge";
  m.shards = {shard(1), shard(2), shard(3), foreign};
  const std::string msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find((foreign / "sweep.yaml").string() + ": not the sweep of"), std::string::npos) << msg;
  EXPECT_NE(msg.find("seed: 8 against 7"), std::string::npos) << msg;
}

TEST_F(Merge, RefusesAFolderWithoutSweepYaml) {
  const fs::path empty = *root_ / "not_an_output";
  fs::create_directories(empty);
  MergeOptions m;
  m.out = *root_ / "none";
  m.shards = {shard(1), empty};
  const std::string msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find((empty / "sweep.yaml").string() + ": missing"), std::string::npos) << msg;
}

TEST(SweepRecord, ReadsBackWhatItWroteAndRebuildsTheSameSweep) {
  const fs::path dir = cp::test::freshDir("sweep_record");
  SweepOptions o = smallSweep();
  o.widths = {1.8, 1.234567890123};
  o.movers = "mixed";
  o.shard_index = 2;
  o.shard_count = 3;
  const Sweep s = prepareSweep(o);
  SweepRecord r = sweepRecordOf(s, dir / "objects.yaml");
  r.complete = true;
  r.trials_done = r.shard_trials;
  writeSweepRecord(r, dir);
  const SweepRecord back = readSweepRecord(dir / "sweep.yaml");
  EXPECT_EQ(sweepDifference(back, r), "");
  EXPECT_EQ(back.options.widths, o.widths);  // exact doubles
  EXPECT_EQ(back.options.shard_index, 2);
  EXPECT_EQ(back.options.movers, "mixed");
  SweepRecord without = r;
  without.options.movers.clear();
  EXPECT_NE(sweepDifference(back, without).find("movers"), std::string::npos);  // shards of other sweeps
  EXPECT_EQ(back.sweep_trials, 48u);
  EXPECT_EQ(back.shard_trials, 16u);
  EXPECT_TRUE(back.complete);
  const Sweep whole = prepareSweep(wholeSweepOptions(back));
  EXPECT_EQ(whole.plan().size(), 48u);
  SweepOptions one = o;
  one.shard_index = one.shard_count = 1;
  EXPECT_EQ(whole.plan().at(47).seed, prepareSweep(one).plan().at(47).seed);
  fs::remove_all(dir);
}

TEST(MergeSweep, ADrawnObjectSetAndAConfigAreRebuiltFromTheShardsAlone) {
  const fs::path root = cp::test::freshDir("eval_merge_config");
  const fs::path config = root / "world.yaml";
  std::ofstream(config) << "eval: {time_limit: 40, objects: {contact_friction: 0.3}}\n"
                        << "controller: {v_max: 0.12}\n";
  SweepOptions o;
  o.controllers = {"ours"};
  o.paths = {"straight"};
  o.widths = {1.8, 1.4};
  o.objects = "random:2";
  o.object_seed = 11;
  o.trials = 2;
  o.config = config.string();
  runShard(o, 1, 1, root / "whole", false);
  runShard(o, 1, 2, root / "s1", false);
  runShard(o, 2, 2, root / "s2", false);
  fs::remove(config);  // the merge reads the shards' copy

  MergeOptions m;
  m.out = root / "merged";
  m.shards = {root / "s1", root / "s2"};
  m.figures = false;
  EXPECT_EQ(mergeShards(m).trials, 8u);
  EXPECT_EQ(slurp(root / "merged" / "trials.csv"), slurp(root / "whole" / "trials.csv"));
  EXPECT_EQ(slurp(root / "merged" / "summary.md"), slurp(root / "whole" / "summary.md"));
  EXPECT_EQ(slurp(root / "merged" / "objects.yaml"), slurp(root / "whole" / "objects.yaml"));
  const SweepRecord rec = readSweepRecord(root / "merged" / "sweep.yaml");
  EXPECT_EQ(rec.time_limit, 40.0);  // from the config's eval: mapping
  EXPECT_FALSE(rec.config_hash.empty());

  // A shard's copy of the config changed after it ran: refused, naming it.
  std::ofstream(root / "s1" / "sweep_config.yaml") << "eval: {time_limit: 41}\n";
  m.out = root / "merged2";
  const std::string msg = cp::test::messageOf([&] { mergeShards(m); });
  EXPECT_NE(msg.find((root / "s1" / "sweep_config.yaml").string() + ": not the config the shards ran with"),
            std::string::npos)
      << msg;
  fs::remove_all(root);
}

// A sweep with movers: the merged summary.md has the whole sweep's Movers
// section (contacts, time stopped, clearance), from trials_exact.csv.
TEST(MergeSweep, ASweepWithMoversMergesItsMoversSection) {
  const fs::path root = cp::test::freshDir("eval_merge_movers");
  SweepOptions o = smallSweep();
  o.controllers = {"ours"};
  o.paths = {"straight"};
  o.widths = {1.4};
  o.trials = 2;
  o.movers = "crossing";
  runShard(o, 1, 1, root / "whole", false);
  runShard(o, 1, 2, root / "s1", false);
  runShard(o, 2, 2, root / "s2", false);
  MergeOptions m;
  m.out = root / "merged";
  m.shards = {root / "s2", root / "s1"};
  m.figures = false;
  mergeShards(m);
  const std::string whole = slurp(root / "whole" / "summary.md");
  ASSERT_NE(whole.find("Movers"), std::string::npos) << whole;
  EXPECT_EQ(slurp(root / "merged" / "summary.md"), whole);
  EXPECT_EQ(slurp(root / "merged" / "trials_exact.csv"), slurp(root / "whole" / "trials_exact.csv"));
  const std::string exact = slurp(root / "whole" / "trials_exact.csv");
  EXPECT_NE(exact.find(",crossing,"), std::string::npos) << exact;
  fs::remove_all(root);
}
