// The oracle, eval's feasibility reference: it delivers a drawn object that
// the paper's controller fails on (the same trial: seed, start, noise), is
// known by eval's controller names, and the feasibility tally counts the
// trials nobody delivered as infeasible (beside the oracle's own failures)
// and every controller's rates over the feasible ones.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "eval/feasibility_tally.hpp"
#include "eval/oracle_controller.hpp"
#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"
#include "fake_results.hpp"
#include "sim/random_objects.hpp"

using namespace cp;
using namespace cp::eval;

TEST(Oracle, DeliversADrawnObjectThePaperControllerFails) {
  // Object 0 of seed 2 (a 0.27 m disc), straight path, w = 1.4 m, the
  // robot starting beside it: the paper's controller pushes it out of the
  // corridor (measured: delivered with a violation), the oracle delivers it
  // within the corridor.
  const std::vector<sim::ObjectSpec> objects = sim::drawRandomObjects(1, 2, sim::WorldParams{}).objects;
  ProtocolOptions proto;
  proto.controllers = {"paper", kOracleName};
  proto.paths = {"straight"};
  proto.widths = {1.4};
  proto.trials = 1;
  const std::vector<TrialSpec> specs = expandTrials(proto, {objects[0].name});
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].seed, specs[1].seed);  // the same trial for both
  TrialConfig cfg;
  cfg.time_limit = 120.0;
  const TrialResult paper = runTrial(specs[0], objects[0], cfg);
  const TrialResult oracle = runTrial(specs[1], objects[0], cfg);
  EXPECT_FALSE(paper.success()) << paper.reason << ", final error " << paper.final_error_m;
  EXPECT_TRUE(oracle.delivered) << oracle.reason << ", final error " << oracle.final_error_m;
  EXPECT_TRUE(oracle.success()) << "max violation " << oracle.max_violation_m;
  EXPECT_EQ(oracle.end_state, "done");
}

TEST(Oracle, IsOneOfEvalsControllersButNotControls) {
  EXPECT_NO_THROW(requireEvalController(kOracleName));
  EXPECT_NO_THROW(requireEvalController("paper"));
  try {
    requireEvalController("orakel");
    FAIL() << "an unknown name passed";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--controllers"), std::string::npos) << what;
    EXPECT_NE(what.find("oracle"), std::string::npos) << what;
  }
  EXPECT_TRUE(runsOracle({"ours", kOracleName}));
  EXPECT_FALSE(runsOracle({"ours", "paper"}));
}

namespace {
TrialResult fake(const std::string& controller, const std::string& object, bool delivered, bool violated,
                 double width = 1.4, int trial = 0) {
  TrialResult r = eval_test::fakeResult(controller, "straight", width, delivered, violated);
  r.spec.object = object;
  r.spec.trial = trial;
  return r;
}
}  // namespace

TEST(FeasibilityTally, CountsWhatNobodyDeliveredAsInfeasibleAndRatesOverTheRest) {
  FeasibilityTally t;
  // ours before the oracle, paper after it: the join waits for either order.
  t.add(fake("ours", "a", true, false));
  t.add(fake("ours", "b", true, true));  // delivered with a violation: no success
  t.add(fake("ours", "c", true, false));
  t.add(fake("ours", "d", false, false));
  EXPECT_FALSE(t.hasOracle());
  t.add(fake(kOracleName, "a", true, false));
  t.add(fake(kOracleName, "b", true, true));    // delivered (a violation does not make it infeasible)
  t.add(fake(kOracleName, "c", false, false));  // the oracle failed, ours and paper delivered: feasible
  t.add(fake(kOracleName, "d", false, false));  // nobody delivered: infeasible
  t.add(fake("paper", "a", false, false));
  t.add(fake("paper", "b", true, false));
  t.add(fake("paper", "c", true, false));
  t.add(fake("paper", "d", false, false));
  // Another width: its own cells and its own counts.
  t.add(fake(kOracleName, "a", false, false, 1.0));
  t.add(fake("ours", "a", true, false, 1.0));
  ASSERT_TRUE(t.hasOracle());

  const FeasibilityTally::Infeasible wide = t.infeasible("straight", 1.4);
  EXPECT_EQ(wide.oracle_trials, 4u);
  EXPECT_EQ(wide.infeasible, 1u);
  EXPECT_EQ(wide.oracle_failed, 2u);
  EXPECT_EQ(t.infeasible("straight", 1.0).infeasible, 0u);
  EXPECT_EQ(t.infeasible("straight", 1.0).oracle_failed, 1u);
  EXPECT_EQ(t.infeasibleTotal(), 1u);

  const auto cells = t.cells();
  ASSERT_EQ(cells.size(), 5u);  // ours, oracle, paper at 1.4; oracle, ours at 1.0
  const auto& ours = cells[0];
  EXPECT_EQ(ours.controller, "ours");
  EXPECT_EQ(ours.trials, 4u);
  EXPECT_EQ(ours.success, 2u);
  EXPECT_EQ(ours.delivered, 3u);
  EXPECT_EQ(ours.feasible, 3u);  // a, b, c
  EXPECT_EQ(ours.feasible_success, 2u);
  EXPECT_EQ(ours.feasible_delivered, 3u);
  const auto& oracle = cells[1];
  EXPECT_EQ(oracle.controller, kOracleName);
  EXPECT_EQ(oracle.feasible, 3u);
  EXPECT_EQ(oracle.feasible_delivered, 2u);
  const auto& paper = cells[2];
  EXPECT_EQ(paper.controller, "paper");
  EXPECT_EQ(paper.success, 2u);
  EXPECT_EQ(paper.feasible, 3u);
  EXPECT_EQ(paper.feasible_success, 2u);
  EXPECT_EQ(cells[4].controller, "ours");
  EXPECT_EQ(cells[4].feasible, 1u);

  const std::string md = t.markdown();
  EXPECT_NE(md.find("## Feasibility"), std::string::npos) << md;
  EXPECT_NE(md.find("| straight | 1 of 4 infeasible (oracle failed 2) | 0 of 1 infeasible (oracle failed 1) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Total infeasible: 1."), std::string::npos) << md;
  EXPECT_NE(md.find("| ours | straight | 1.4 | 50% | 67% | 75% | 100% | 4 | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ours | straight | 1.0 | 100% | 100% | 100% | 100% | 1 | 1 |"), std::string::npos) << md;
}

TEST(FeasibilityTally, SaysNothingWithoutTheOracle) {
  FeasibilityTally t;
  t.add(fake("ours", "a", true, false));
  EXPECT_FALSE(t.hasOracle());
  EXPECT_TRUE(t.markdown().empty());
  EXPECT_EQ(t.infeasibleTotal(), 0u);
}
