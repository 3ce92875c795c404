// The pieces that let eval stream a sweep of any size: the plan computes
// each trial on demand, the batch hands results over in order with a
// bounded number in flight, trials.csv is flushed row by row, and the tally
// (counts and bounded samples) gives the same summary as the whole vector.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "eval/batch.hpp"
#include "eval/protocol.hpp"
#include "eval/report.hpp"
#include "eval/tally.hpp"
#include "fake_results.hpp"

using namespace cp;
using namespace cp::eval;

namespace {

long rowsOf(const std::filesystem::path& file) {
  std::ifstream in(file);
  long n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n - 1;  // the header
}

}  // namespace

TEST(TrialPlan, ComputesTheSameTrialsAsTheExpansionInTheSameOrder) {
  ProtocolOptions o;
  o.controllers = {"paper", "dipole"};
  o.widths = {1.8, 1.0};
  o.trials = 3;
  for (int k = 1; k <= 3; ++k) {
    o.shard_index = k;
    o.shard_count = 3;
    const TrialPlan plan(o, {"a", "b"});
    // The expansion as it always was: every combination, trial innermost,
    // every N-th for shard K of N.
    std::vector<TrialSpec> expected;
    std::size_t index = 0;
    for (const auto& c : o.controllers)
      for (const auto& p : o.paths)
        for (double w : o.widths)
          for (const std::string ob : {"a", "b"})
            for (int t = 0; t < o.trials; ++t, ++index)
              if (static_cast<int>(index % 3) == k - 1) expected.push_back({c, p, w, ob, t, 0});
    ASSERT_EQ(plan.size(), expected.size());
    for (std::uint64_t i = 0; i < plan.size(); ++i) {
      const TrialSpec s = plan.at(i);
      const TrialSpec& e = expected[static_cast<std::size_t>(i)];
      EXPECT_EQ(s.controller, e.controller);
      EXPECT_EQ(s.path, e.path);
      EXPECT_EQ(s.width, e.width);
      EXPECT_EQ(s.object, e.object);
      EXPECT_EQ(s.trial, e.trial);
    }
  }
}

TEST(TrialPlan, AHundredMillionTrialsCostNothingUntilAsked) {
  ProtocolOptions o;
  o.controllers = {"paper"};
  o.paths = {"straight"};
  o.widths = {1.8};
  o.trials = 100000000;
  const TrialPlan plan(o, {"small_cylinder"});
  ASSERT_EQ(plan.size(), 100000000u);
  const TrialSpec last = plan.at(plan.size() - 1);
  EXPECT_EQ(last.trial, 99999999);
  EXPECT_EQ(last.object, "small_cylinder");
  // Its seed is the one the trial has in a small sweep of the same cell.
  o.trials = 3;
  EXPECT_EQ(TrialPlan(o, {"small_cylinder"}).at(2).seed, plan.at(2).seed);
  // find(): the first controller's trial 0 of each cell, only in its shard.
  o.trials = 2;
  o.shard_index = 2;
  o.shard_count = 2;
  const TrialPlan shard(o, {"small_cylinder"});
  EXPECT_FALSE(shard.find(0, 0, 0, 0, 0).has_value());
  ASSERT_TRUE(shard.find(0, 0, 0, 0, 1).has_value());
  EXPECT_EQ(shard.find(0, 0, 0, 0, 1)->trial, 1);
}

TEST(StreamBatch, HandsResultsOverInOrderWithABoundedNumberInFlight) {
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  ProtocolOptions o;
  o.controllers = {"paper"};
  o.paths = {"straight"};
  o.widths = {1.8};
  o.objects = {"small_cylinder"};
  o.trials = 60;
  const TrialPlan plan(o, {"small_cylinder"});
  TrialConfig cfg;
  cfg.sensing = "perfect";
  cfg.time_limit = 1.0;  // simulated seconds: ~2 ms of CPU per trial
  const int jobs = 3;
  std::atomic<std::uint64_t> delivered{0};
  std::atomic<std::uint64_t> most_ahead{0};
  std::vector<int> order;
  streamBatch(
      plan.size(),
      [&](std::uint64_t i) {
        // Started trial i while `delivered` had gone: i - delivered are in flight before it.
        const std::uint64_t ahead = i - delivered.load();
        std::uint64_t m = most_ahead.load();
        while (ahead > m && !most_ahead.compare_exchange_weak(m, ahead)) {
        }
        return plan.at(i);
      },
      objects, cfg, jobs,
      [&](const TrialResult& r) {
        order.push_back(r.spec.trial);
        delivered.fetch_add(1);
      });
  ASSERT_EQ(order.size(), 60u);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
  EXPECT_LT(most_ahead.load(), static_cast<std::uint64_t>(jobs) * kTrialsInFlightPerJob);
}

TEST(StreamBatch, AFailingSinkStopsTheBatchAndIsRethrown) {
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  ProtocolOptions o;
  o.controllers = {"paper"};
  o.paths = {"straight"};
  o.widths = {1.8};
  o.trials = 1000000;
  const TrialPlan plan(o, {"small_cylinder"});
  TrialConfig cfg;
  cfg.sensing = "perfect";
  cfg.time_limit = 1.0;
  std::atomic<std::uint64_t> started{0};
  int sunk = 0;
  EXPECT_THROW(streamBatch(
                   plan.size(),
                   [&](std::uint64_t i) {
                     started.fetch_add(1);
                     return plan.at(i);
                   },
                   objects, cfg, 2,
                   [&](const TrialResult&) {
                     if (++sunk == 5) throw RuntimeFault("disk full");
                   }),
               RuntimeFault);
  EXPECT_EQ(sunk, 5);
  EXPECT_LE(started.load(), 5u + 2u * kTrialsInFlightPerJob);
}

TEST(TrialsCsv, EachRowIsOnDiskAsSoonAsItIsAppended) {
  const auto file = std::filesystem::temp_directory_path() / "cp_eval_streaming_rows.csv";
  TrialsCsvWriter csv(file);
  EXPECT_EQ(rowsOf(file), 0);
  for (int i = 1; i <= 3; ++i) {
    csv.append(eval_test::fakeResult("paper", "sine", 1.6, true, false));
    EXPECT_EQ(rowsOf(file), i);  // read back while the writer still holds the file
  }
}

TEST(EvalTally, GivesTheSummaryOfTheWholeVector) {
  std::vector<TrialResult> rs;
  for (int i = 0; i < 9; ++i) {
    TrialResult r = eval_test::fakeResult(i % 2 ? "paper" : "dipole", i % 3 ? "sine" : "straight", i % 4 ? 1.6 : 1.0,
                                          i % 5 != 0, i % 7 == 0);
    r.time_s = 20.0 + i;
    r.robot_path_m = 4.0 + 0.1 * i;
    r.object_path_m = 3.5;
    rs.push_back(r);
  }
  EvalTally tally;
  for (const auto& r : rs) tally.add(r);
  EXPECT_EQ(tally.trials(), 9u);
  EXPECT_EQ(summaryMarkdown(tally), summaryMarkdown(rs));
  // The efficiency medians of a cell, exactly as from the pointers of its trials.
  std::vector<const TrialResult*> cell;
  for (const auto& r : rs)
    if (r.spec.controller == "paper" && r.spec.path == "sine" && r.spec.width == 1.6) cell.push_back(&r);
  const TallyCell* t = tally.find("paper", "sine", 1.6);
  ASSERT_NE(t, nullptr);
  const CellEfficiency a = cellEfficiency(cell, 6.0, 0.15), b = cellEfficiency(*t, 6.0, 0.15);
  EXPECT_EQ(a.delivered, b.delivered);
  EXPECT_NEAR(a.time_ratio, b.time_ratio, 1e-12);
  EXPECT_NEAR(a.path_ratio, b.path_ratio, 1e-12);
}

TEST(BoundedSample, IsExactUpToItsCapacityAndBoundedBeyond) {
  BoundedSample s;
  for (int i = 1; i <= 5; ++i) s.add(i);
  EXPECT_TRUE(s.exact());
  EXPECT_DOUBLE_EQ(s.median(), 3.0);
  s.add(6);
  EXPECT_DOUBLE_EQ(s.median(), 3.5);
  // 10 x its capacity of values 0 .. n-1: a uniform sample's median is
  // within 1 % of n / 2 (its standard error is ~0.3 %).
  BoundedSample big;
  const std::uint64_t n = 10 * BoundedSample::kCapacity;
  for (std::uint64_t i = 0; i < n; ++i) big.add(static_cast<double>(i));
  EXPECT_FALSE(big.exact());
  EXPECT_EQ(big.count(), n);
  EXPECT_NEAR(big.median(), 0.5 * static_cast<double>(n), 0.01 * static_cast<double>(n));
}
