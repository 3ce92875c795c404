// `corridor_push eval merge` on the command line: the shards of a sweep run
// by the executable merge into the whole sweep's trials.csv and summary.md;
// a missing shard is refused with exit 2 and named; the log states the
// sweep's cost before and after.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fresh_dir.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using cp::test::readFile;
using cp::test::run;

namespace {
std::vector<std::string> sweep(const std::string& out, const std::string& shard) {
  return {"eval", "--sensing", "noisy", "--controllers", "ours", "--paths", "straight", "--widths", "1.8,1.4",
          "--objects", "small_cylinder", "--trials", "2", "--time-limit", "60", "--jobs", "1", "--no-figures",
          "--shard", shard, "--out", out};
}
}  // namespace

TEST(EvalMergeCli, ShardsMergeIntoTheWholeSweepAndAMissingOneExits2) {
  const fs::path dir = cp::test::freshDir("eval_merge_cli");
  const std::string log = (dir / "log.txt").string();
  const auto whole = run(sweep((dir / "whole").string(), "1/1"), log);
  ASSERT_EQ(whole.code, 0) << whole.output;
  // The cost, stated before the trials (from the measured cost per trial) and measured after.
  EXPECT_NE(whole.output.find("4 trials, estimated 0.00 CPU-hours (0.075 CPU-s per trial, sensing noisy)"),
            std::string::npos)
      << whole.output;
  EXPECT_NE(whole.output.find("eval: measured "), std::string::npos) << whole.output;
  for (const std::string k : {"1", "2"})
    ASSERT_EQ(run(sweep((dir / ("s" + k)).string(), k + "/2"), log).code, 0) << readFile(log);

  const auto missing = run({"eval", "merge", (dir / "m1").string(), (dir / "s2").string()}, log);
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("shard 1/2 missing"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir / "m1" / "trials.csv"));

  // eval's own options would be ignored by the merge: refused.
  const auto option = run({"eval", "--seed", "3", "merge", (dir / "m1").string(), (dir / "s1").string(),
                           (dir / "s2").string()},
                          log);
  EXPECT_EQ(option.code, 2) << option.output;
  EXPECT_NE(option.output.find("--seed is an option of eval, not of merge"), std::string::npos) << option.output;

  const auto merged = run({"eval", "merge", "--no-figures", (dir / "m").string(), (dir / "s2").string(),
                           (dir / "s1").string()},
                          log);
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_EQ(readFile((dir / "m" / "trials.csv").string()), readFile((dir / "whole" / "trials.csv").string()));
  EXPECT_EQ(readFile((dir / "m" / "summary.md").string()), readFile((dir / "whole" / "summary.md").string()));
  EXPECT_NE(merged.output.find("4 trials of 2 shards"), std::string::npos) << merged.output;
  fs::remove_all(dir);
}
