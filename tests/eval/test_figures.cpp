// The evaluation's figures: Table I cells counted per controller with the
// paper's rates beside them, and every figure file written from real runs.
#include <gtest/gtest.h>

#include <filesystem>

#include "eval/figures.hpp"
#include "eval/protocol.hpp"
#include "fake_results.hpp"

using namespace cp;
using namespace cp::eval;
namespace fs = std::filesystem;

using eval_test::fakeResult;

TEST(EvalFigures, SuccessTableCountsOneControllersCellsWithThePapersRates) {
  const std::vector<TrialResult> rs = {
      fakeResult("ours", "sine", 1.6, true, false), fakeResult("ours", "sine", 1.6, true, true),
      fakeResult("ours", "sine", 1.6, false, false), fakeResult("ours", "straight", 1.0, true, false),
      fakeResult("dipole", "sine", 1.6, true, false)};
  const plots::SuccessTable t = successTable(rs, "ours");
  EXPECT_EQ(t.controller, "ours");
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_EQ(t.cells[0].path, "sine");
  EXPECT_EQ(t.cells[0].trials, 3);
  EXPECT_EQ(t.cells[0].successes, 1);  // delivered with a violation is no success
  EXPECT_DOUBLE_EQ(t.cells[0].reference_percent, 84.0);
  EXPECT_EQ(t.cells[1].trials, 1);
  EXPECT_TRUE(std::isnan(t.cells[1].reference_percent));  // Table I has no w = 1.0 m
}

TEST(EvalFigures, WritesEveryFigureOfASmallEvaluation) {
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  ProtocolOptions proto;
  proto.controllers = {"ours"};
  proto.paths = {"sine"};
  proto.widths = {1.8, 1.0};
  proto.objects = {"large_box"};
  proto.trials = 1;
  const auto specs = expandTrials(proto, {"large_box"});
  TrialConfig cfg;
  cfg.time_limit = 15.0;  // simulated seconds: the figures, not the deliveries, are under test
  std::vector<TrialResult> results;
  for (const auto& s : specs) results.push_back(runTrial(s, sim::findObject(objects, s.object), cfg));
  const fs::path out = fs::temp_directory_path() / "cp_eval_figures_test";
  fs::remove_all(out);
  fs::create_directories(out);
  writeEvalFigures(specs, results, objects, cfg, out);
  for (const std::string stem : {"table1_ours", "trajectories_sine", "fig6_sine", "fig8_corridor_widths", "activation",
                                 "signals", "compensation"})
    for (const std::string ext : {".png", ".svg"}) {
      const fs::path f = out / (stem + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
}
