// The oracle as a search over whole policies (eval/oracle_trial.hpp): it
// delivers every trial `ours` delivers (the same trial: seed, start, noise)
// on drawn objects, and the diagonal cart `ours` cannot push on the
// straight path; it keeps the best outcome of what it tried and names it.
#include <gtest/gtest.h>

#include <string>

#include "eval/oracle_controller.hpp"
#include "eval/oracle_trial.hpp"
#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"
#include "fake_results.hpp"
#include "sim/random_objects.hpp"

using namespace cp;
using namespace cp::eval;

namespace {

TrialSpec trialOf(const std::string& controller, const std::string& object, const std::string& path, double width) {
  ProtocolOptions proto;
  proto.controllers = {controller};
  proto.paths = {path};
  proto.widths = {width};
  proto.trials = 1;
  return expandTrials(proto, {object}).front();
}

}  // namespace

TEST(Oracle, DeliversEveryTrialOursDeliversOnDrawnObjects) {
  // Eight drawn objects of seed 5 on the straight path at w = 1.4 m. The
  // short-horizon planner alone (policy mpc, the oracle before the search)
  // missed trials `ours` delivers; the search runs `ours` on the trial's own
  // sensing among its policies, so what `ours` delivers it delivers too.
  const std::vector<sim::ObjectSpec> objects = sim::drawRandomObjects(8, 5, sim::WorldParams{}).objects;
  TrialConfig cfg;
  cfg.time_limit = 120.0;
  int ours_success = 0, oracle_success = 0;
  for (const sim::ObjectSpec& o : objects) {
    const TrialResult ours = runTrial(trialOf("ours", o.name, "straight", 1.4), o, cfg);
    const TrialResult oracle = runTrial(trialOf(kOracleName, o.name, "straight", 1.4), o, cfg);
    EXPECT_EQ(oracle.spec.seed, ours.spec.seed);
    if (ours.delivered) {
      EXPECT_TRUE(oracle.delivered) << o.name << ": " << oracle.reason;
    }
    if (ours.success()) {
      EXPECT_TRUE(oracle.success()) << o.name << ": " << oracle.reason;
    }
    ours_success += ours.success();
    oracle_success += oracle.success();
    EXPECT_EQ(oracle.spec.controller, kOracleName);
    EXPECT_NE(oracle.reason.find("[oracle: "), std::string::npos) << oracle.reason;
  }
  EXPECT_GE(oracle_success, ours_success);
  EXPECT_GE(oracle_success, 6);  // measured: 6 of 8
}

TEST(Oracle, KeepsTheBestOutcomeOfEveryPolicyTried) {
  const sim::ObjectSpec o = sim::drawRandomObjects(3, 5, sim::WorldParams{}).objects[2];
  TrialConfig cfg;
  cfg.time_limit = 60.0;
  const std::vector<OraclePolicy> policies = {{"paper", true}, {"dipole", true}, {"ours-sensed", false}};
  const OracleSearch s = searchOracleTrial(trialOf(kOracleName, o.name, "sine", 1.4), o, cfg, true, policies);
  ASSERT_EQ(s.tried.size(), policies.size());
  for (const auto& [name, r] : s.tried) {
    EXPECT_FALSE(betterOutcome(r, s.best)) << name << " beat the kept " << s.policy;
    EXPECT_EQ(r.spec.controller, std::string(kOraclePolicyPrefix) + name);
  }
  EXPECT_EQ(s.best.spec.controller, kOracleName);
  EXPECT_NE(s.best.reason.find("[oracle: " + s.policy + "]"), std::string::npos) << s.best.reason;
  // The policy on the trial's own sensing is the `ours` trial itself.
  const TrialResult ours = runTrial(trialOf("ours", o.name, "sine", 1.4), o, cfg);
  const TrialResult& sensed = s.tried.back().second;
  EXPECT_EQ(sensed.delivered, ours.delivered);
  EXPECT_DOUBLE_EQ(sensed.time_s, ours.time_s);
  EXPECT_DOUBLE_EQ(sensed.final_error_m, ours.final_error_m);
}

TEST(Oracle, OrdersOutcomesSuccessThenRobotOnlyExcursionThenDeliveryThenDistance) {
  TrialResult success = eval_test::fakeResult(kOracleName, "straight", 1.4, true, false);
  TrialResult robot_out = eval_test::fakeResult(kOracleName, "straight", 1.4, true, true);
  TrialResult object_out = robot_out;
  object_out.object_violated = true;
  TrialResult near = eval_test::fakeResult(kOracleName, "straight", 1.4, false, false);
  near.final_error_m = 0.2;
  TrialResult far = near;
  far.final_error_m = 0.5;
  EXPECT_TRUE(betterOutcome(success, robot_out));
  EXPECT_TRUE(betterOutcome(robot_out, object_out));
  EXPECT_TRUE(betterOutcome(object_out, near));
  EXPECT_TRUE(betterOutcome(near, far));
  EXPECT_FALSE(betterOutcome(far, near));
  EXPECT_FALSE(betterOutcome(near, near));
}
