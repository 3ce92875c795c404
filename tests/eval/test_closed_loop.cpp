// Closed-loop trials of the skill (`ours`, the product's default) in the
// simulated world: the paper's protocol at a few settings, fixed seeds, and
// bit-for-bit reproducibility.
#include <gtest/gtest.h>

#include <cstdio>

#include "eval/trial_runner.hpp"
#include "sim/object_set.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::eval;

using cp::test::defaultObjects;

namespace {
TrialResult run(const std::string& path, double width, const std::string& object, std::uint64_t seed) {
  TrialConfig cfg;
  const TrialSpec spec{"ours", path, width, object, 0, seed};
  const TrialResult r = runTrial(spec, cp::test::defaultObject(object), cfg);
  std::printf("[measured] %s w=%.1f %s seed=%llu: delivered=%d violated=%d time=%.1fs error=%.3fm (%s)\n",
              path.c_str(), width, object.c_str(), static_cast<unsigned long long>(seed), r.delivered,
              r.corridor_violated, r.time_s, r.final_error_m, r.reason.c_str());
  return r;
}
}  // namespace

class ClosedLoop : public ::testing::TestWithParam<std::tuple<std::string, double, std::string>> {};

TEST_P(ClosedLoop, SkillDeliversWithoutViolation) {
  const auto& [path, width, object] = GetParam();
  for (std::uint64_t seed : {11u, 12u}) {
    const TrialResult r = run(path, width, object, seed);
    EXPECT_TRUE(r.delivered) << "seed " << seed << ": " << r.reason;
    EXPECT_FALSE(r.corridor_violated) << "seed " << seed << ": max violation " << r.max_violation_m;
  }
}

INSTANTIATE_TEST_SUITE_P(
    TableIProtocol, ClosedLoop,
    ::testing::Values(std::make_tuple("straight", 1.6, "small_cylinder"), std::make_tuple("straight", 1.6, "large_box"),
                      std::make_tuple("straight", 1.6, "long_box_offset_com"), std::make_tuple("sine", 1.8, "small_cylinder"),
                      std::make_tuple("sine", 1.8, "large_box"), std::make_tuple("sine", 1.8, "long_box_offset_com"),
                      // The rail that no push direction turns: delivered because the robot
                      // steers it by turning (control/README.md, "Steering by turning"); with
                      // push_yaw_steer_gain 0 all four of these trials end "no progress".
                      std::make_tuple("straight", 1.4, "wheeled_toy"), std::make_tuple("sine", 1.4, "wheeled_toy")));

TEST(ClosedLoopDeterminism, SameSeedSameTrialBitForBit) {
  const TrialResult a = run("sine", 1.6, "large_box", 7);
  const TrialResult b = run("sine", 1.6, "large_box", 7);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.robot_path_m, b.robot_path_m);
  EXPECT_EQ(a.object_path_m, b.object_path_m);
  EXPECT_EQ(a.final_error_m, b.final_error_m);
  const TrialResult c = run("sine", 1.6, "large_box", 8);
  EXPECT_NE(a.robot_path_m, c.robot_path_m);  // the seed does change the trial
}

// `eval --sensing vision`: the trial renders its overhead camera every tick
// and runs the real perception (detector, floor poses, state estimator)
// through the same session as `run`; the embedded scene's tags.
TEST(ClosedLoopVision, ATrialWithTheRenderedCameraDelivers) {
  TrialConfig cfg;
  cfg.sensing = "vision";
  const pipeline::Scene scene = pipeline::loadScene(pipeline::defaultScenePath());
  cfg.vision.tags = scene.tags;
  cfg.vision.perception = scene.perception;
  const TrialSpec spec{"ours", "straight", 1.6, "large_box", 0, 21};
  const TrialResult r = runTrial(spec, cp::test::defaultObject("large_box"), cfg);
  std::printf("[measured] vision trial: delivered=%d violated=%d time=%.1fs error=%.3fm (%s)\n", r.delivered,
              r.corridor_violated, r.time_s, r.final_error_m, r.reason.c_str());
  EXPECT_TRUE(r.delivered) << r.reason;
  EXPECT_GT(r.time_s, 5.0) << "the push ran (the camera saw robot and object)";
}
