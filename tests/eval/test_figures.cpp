// The evaluation's figures: Table I cells counted per controller with the
// paper's rates beside them, and every figure file written from real runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "eval/figures.hpp"
#include "eval/protocol.hpp"
#include "fake_results.hpp"

using namespace cp;
using namespace cp::eval;
namespace fs = std::filesystem;

using eval_test::fakeResult;

namespace {

/// `ours` on the sine at `widths` with one object of data/objects.yaml, one
/// trial each, 15 simulated seconds (the figures, not the deliveries, are
/// under test), and every figure of it written into a fresh temp/<dir>.
fs::path figuresOfASineSweep(const std::string& object, const std::vector<double>& widths, const std::string& dir) {
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  ProtocolOptions proto;
  proto.controllers = {"ours"};
  proto.paths = {"sine"};
  proto.widths = widths;
  proto.objects = {object};
  proto.trials = 1;
  const auto specs = expandTrials(proto, {object});
  TrialConfig cfg;
  cfg.time_limit = 15.0;
  std::vector<TrialResult> results;
  for (const auto& s : specs) results.push_back(runTrial(s, sim::findObject(objects, s.object), cfg));
  const fs::path out = fs::temp_directory_path() / dir;
  fs::remove_all(out);
  fs::create_directories(out);
  writeEvalFigures(specs, results, objects, cfg, out);
  return out;
}

}  // namespace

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
  const fs::path out = figuresOfASineSweep("large_box", {1.8, 1.0}, "cp_eval_figures_test");
  for (const std::string stem : {"table1_ours", "efficiency", "trajectories_sine", "fig6_sine", "fig8_corridor_widths", "activation",
                                 "signals", "compensation"})
    for (const std::string ext : {".png", ".svg"}) {
      const fs::path f = out / (stem + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
  // The example trials' telemetry, one row per tick.
  for (const std::string csv : {"trace_ours_sine_w1.80.csv", "trace_ours_sine_w1.00.csv"}) {
    ASSERT_TRUE(fs::exists(out / csv)) << csv;
    EXPECT_GT(fs::file_size(out / csv), 10000u) << csv;
  }
  // The box's friction is isotropic: no figure of a learned axis.
  EXPECT_FALSE(fs::exists(out / "learned_response.png"));
}

TEST(EvalFigures, AnAnisotropicObjectGetsWhatTheSkillLearnedOfIt) {
  // The wheeled toy rolls along its length (easy_axis_ratio 0.08): `ours`
  // learns its axis from the pushed steps, written per tick to the trace
  // and drawn against the simulator's true axis.
  const fs::path out = figuresOfASineSweep("wheeled_toy", {1.4}, "cp_eval_figures_learned_test");
  for (const std::string ext : {".png", ".svg"}) EXPECT_TRUE(fs::exists(out / ("learned_response" + ext))) << ext;
  // The trace's learned columns: the verdict (last column) on most ticks of
  // the push, from the first pushed steps on.
  std::ifstream csv(out / "trace_ours_sine_w1.40.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",object_yaw,learned_axis,learned_consistency,learned_rail"), std::string::npos) << header;
  int rows = 0, verdicts = 0;
  while (std::getline(csv, line)) {
    ++rows;
    const std::string last = line.substr(line.rfind(',') + 1);
    if (last == "0" || last == "1") ++verdicts;
  }
  std::printf("[measured] wheeled toy, 15 s of the sine: a verdict on %d of %d ticks\n", verdicts, rows);
  EXPECT_GT(verdicts, rows / 2);
}

TEST(EvalFigures, EfficiencyTableHasTheMediansOfEachCellsDeliveredTrials) {
  // sine L = 7.64 m, V_max 0.15: the ideal time is 50.9 s.
  const double ideal = protocolPath("sine").length() / 0.15;
  std::vector<TrialResult> rs;
  for (double factor : {1.2, 1.4, 9.0}) {
    TrialResult r = fakeResult("ours", "sine", 1.6, factor < 5.0, false);
    r.time_s = factor * ideal;
    r.robot_path_m = 2.0 * factor;
    r.object_path_m = 2.0;
    rs.push_back(r);
  }
  rs.push_back(fakeResult("paper", "sine", 1.6, false, false));
  const plots::EfficiencyTable t = efficiencyTable(rs, 0.15);
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_EQ(t.cells[0].controller, "ours");
  EXPECT_EQ(t.cells[0].delivered, 2);                    // the undelivered 9x trial is left out
  EXPECT_NEAR(t.cells[0].time_ratio, 1.3, 1e-9);         // median of 1.2 and 1.4
  EXPECT_NEAR(t.cells[0].path_ratio, 1.3, 1e-9);
  EXPECT_EQ(t.cells[1].controller, "paper");
  EXPECT_EQ(t.cells[1].delivered, 0);                     // drawn as "-", no bar
}
