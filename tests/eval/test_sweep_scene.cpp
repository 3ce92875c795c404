// eval --config takes the scene path every push takes: the file is checked
// whole (a misspelt key anywhere is refused), the scene's camera latency
// reaches the vision trials (the same seeded trial with latency 0 and 0.2 s
// runs differently, and summary.md names the latency used), and the
// skill's scene defaults follow the scene's robot.max_speed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "eval/class_tally.hpp"
#include "eval/sweep.hpp"
#include "eval/trial_runner.hpp"
#include "pipeline/scene.hpp"

using namespace cp;
using namespace cp::eval;
namespace fs = std::filesystem;

namespace {

fs::path writeScene(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("cp_eval_sweep_scene_" + name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

/// A scene with only an overhead camera (the embedded intrinsics) of the given latency.
fs::path latencyScene(const std::string& name, double latency) {
  return writeScene(name, "camera:\n  mount: overhead\n  intrinsics: " +
                              (pipeline::dataDir() / "camera_overhead.yaml").string() +
                              "\n  latency: " + std::to_string(latency) + "\neval: {time_limit: 12}\n");
}

SweepOptions visionSweep(const fs::path& config) {
  SweepOptions o;
  o.controllers = {"ours"};
  o.paths = {"straight"};
  o.widths = {1.4};
  o.objects = "large_box";
  o.trials = 1;
  o.seed = 3;
  o.sensing = "vision";
  o.config = config.string();
  return o;
}

TrialResult firstTrial(const Sweep& sweep) {
  TrialConfig cfg = sweep.trial;
  cfg.record_trace = true;
  const TrialSpec spec = sweep.plan().at(0);
  return runTrial(spec, sweep.objects.at(0), cfg);
}

}  // namespace

TEST(EvalSweepScene, CameraLatencyReachesTheVisionTrials) {
  const Sweep prompt = prepareSweep(visionSweep(latencyScene("lat0", 0.0)));
  const Sweep late = prepareSweep(visionSweep(latencyScene("lat2", 0.2)));
  EXPECT_DOUBLE_EQ(late.trial.vision.latency, 0.2);
  const TrialResult a = firstTrial(prompt);
  const TrialResult b = firstTrial(late);
  ASSERT_FALSE(a.trace.empty());
  ASSERT_FALSE(b.trace.empty());
  // The same seed, world and start: only the camera's latency differs, so
  // the estimates (and with them the commands) differ once the push runs.
  double largest = 0.0;
  const std::size_t n = std::min(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(a.trace[i].object_x) || !std::isfinite(b.trace[i].object_x)) continue;
    largest = std::max(largest, std::abs(a.trace[i].object_x - b.trace[i].object_x));
  }
  EXPECT_GT(largest, 0.005) << "the estimated object path with latency 0.2 s equals the one without";

  const ClassTally classes(late.objects);
  const std::string summary = sweepSummaryOptions(late, classes, 1).sections;
  EXPECT_NE(summary.find("overhead camera, latency 0.200 s"), std::string::npos) << summary;
}

TEST(EvalSweepScene, TheConfigIsCheckedWholeAsEveryScene) {
  SweepOptions o = visionSweep(writeScene("typo", "robot: {max_sped: 0.1}\n"));
  o.sensing = "noisy";
  try {
    prepareSweep(o);
    FAIL() << "robot.max_sped accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_sped"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_speed"), std::string::npos) << e.what();
  }
}

TEST(EvalSweepScene, TheSkillTakesTheScenesSpeedAndTolerance) {
  SweepOptions o = visionSweep(writeScene("speed", "robot: {max_speed: 0.12}\ngoal_tolerance: 0.05\n"));
  o.sensing = "noisy";
  const Sweep s = prepareSweep(o);
  EXPECT_DOUBLE_EQ(s.trial.skill.v_max, 0.12);
  EXPECT_DOUBLE_EQ(s.trial.goal_tolerance, 0.05);
  EXPECT_DOUBLE_EQ(s.trial.skill.goal_tolerance, pipeline::kSkillStopFraction * 0.05);
}
