// eval --config takes the scene path every push takes: the file is checked
// whole (a misspelt key anywhere is refused), the scene's camera latency
// reaches the vision trials (the rig delays the frames by the scene's
// latency; the same seeded trial with latency 0 and 0.15 s sees older
// estimates and runs differently; summary.md names the latency used), a
// trial's session is the one `sim` builds from the same scene (timeouts,
// safety, collision monitor, cameras) but for the protocol's plan and
// limits, and the skill's scene defaults follow the scene's robot.max_speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "eval/class_tally.hpp"
#include "eval/sweep.hpp"
#include "eval/trial_runner.hpp"
#include "eval/vision_rig.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"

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
  const Sweep late = prepareSweep(visionSweep(latencyScene("lat15", 0.15)));
  // The rig of a trial delays its frames by the scene's latency.
  const Path path = protocolPath("straight");
  const sim::ObjectSpec& box = late.objects.at(0);
  const VisionRig rig =
      makeVisionRig(path, box, late.trial.vision, trialSessionSetup(path, box, late.trial).cameras, 0.23, 1);
  EXPECT_DOUBLE_EQ(rig.timing.overhead_latency, 0.15);
  EXPECT_DOUBLE_EQ(rig.timing.overhead_latency, pipeline::cameraTiming(late.trial.scene).overhead_latency);
  const TrialResult a = firstTrial(prompt);
  const TrialResult b = firstTrial(late);
  ASSERT_FALSE(a.trace.empty());
  ASSERT_FALSE(b.trace.empty());
  // The estimates are older by about the latency (a fix is stamped with its
  // exposure and arrives 0.15 s later), the tick's period aside.
  std::printf("[measured] mean object estimate age: latency 0: %.3f s, latency 0.15 s: %.3f s; "
              "final error %.3f / %.3f m\n",
              a.object_estimate_age_s, b.object_estimate_age_s, a.final_error_m, b.final_error_m);
  EXPECT_GT(b.object_estimate_age_s - a.object_estimate_age_s, 0.1);
  EXPECT_LT(b.object_estimate_age_s - a.object_estimate_age_s, 0.2);
  // The same seed, world and start: only the camera's latency differs, so
  // the estimates (and with them the commands) differ once the push runs.
  double largest = 0.0;
  const std::size_t n = std::min(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(a.trace[i].object_x) || !std::isfinite(b.trace[i].object_x)) continue;
    largest = std::max(largest, std::abs(a.trace[i].object_x - b.trace[i].object_x));
  }
  EXPECT_GT(largest, 0.005) << "the estimated object path with latency 0.15 s equals the one without";

  const ClassTally classes(late.objects);
  const std::string summary = sweepSummaryOptions(late, classes, 1).sections;
  EXPECT_NE(summary.find("overhead camera, latency 0.150 s"), std::string::npos) << summary;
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
  EXPECT_DOUBLE_EQ(s.trial.scene.skill.v_max, 0.12);
  EXPECT_DOUBLE_EQ(s.trial.scene.goal_tolerance, 0.05);
  EXPECT_DOUBLE_EQ(s.trial.scene.skill.goal_tolerance, pipeline::kSkillStopFraction * 0.05);
}

// Every key of the scene that sets up a push reaches the trial's session as
// it reaches `sim`'s: the staleness limit and the safety layer
// (robot.safety), the collision monitor (its deceleration from the safety
// layer's), the robot's disc, the cameras' latency and rate. Only the goal,
// the object's radius (the protocol's corridor is built for the true one),
// the time limit, the wait and the state log are the protocol's.
TEST(EvalSweepScene, TheTrialsSessionIsSimsFromTheSameScene) {
  const fs::path file = writeScene(
      "session", "robot:\n  radius: 0.25\n  max_speed: 0.2\n  safety: {state_timeout: 0.45, max_linear_accel: 0.5, "
                 "max_angular_speed: 1.2}\ncollision_monitor: {stop_margin: 0.4, stuck_timeout: 5}\n"
                 "goal_tolerance: 0.08\ncamera:\n  mount: overhead\n  intrinsics: " +
                     (pipeline::dataDir() / "camera_overhead.yaml").string() +
                     "\n  latency: 0.12\n  sim: {fps: 15}\nsim: {onboard_fps: 7, control_rate: 20}\n");
  SweepOptions o = visionSweep(file);
  o.sensing = "noisy";
  const Sweep s = prepareSweep(o);
  const Path path = protocolPath("sine");
  const sim::ObjectSpec& box = s.objects.at(0);
  const pipeline::SessionSetup trial = trialSessionSetup(path, box, s.trial);
  pipeline::SessionOverrides at_goal;
  at_goal.goal = path.back();
  const pipeline::SessionSetup sim = pipeline::sessionSetup(pipeline::loadScene(file, pipeline::SceneUse::Tool), at_goal);

  EXPECT_DOUBLE_EQ(trial.session.stale_timeout, 0.45);
  EXPECT_DOUBLE_EQ(trial.session.stale_timeout, sim.session.stale_timeout);
  EXPECT_DOUBLE_EQ(trial.safety.state_timeout, sim.safety.state_timeout);
  EXPECT_DOUBLE_EQ(trial.safety.max_speed, sim.safety.max_speed);
  EXPECT_DOUBLE_EQ(trial.safety.max_angular_speed, 1.2);
  EXPECT_DOUBLE_EQ(trial.safety.max_linear_accel, 0.5);
  EXPECT_DOUBLE_EQ(trial.session.monitor.deceleration, 0.5);
  EXPECT_DOUBLE_EQ(trial.session.monitor.stop_margin, 0.4);
  EXPECT_DOUBLE_EQ(trial.session.monitor.stuck_timeout, sim.session.monitor.stuck_timeout);
  EXPECT_DOUBLE_EQ(trial.session.robot_radius, 0.25);
  EXPECT_DOUBLE_EQ(s.trial.world.robot_radius, 0.25) << "the world's robot is the scene's";
  EXPECT_DOUBLE_EQ(trial.session.goal_tolerance, 0.08);
  EXPECT_DOUBLE_EQ(trial.skill.v_max, sim.skill.v_max);
  EXPECT_DOUBLE_EQ(trial.skill.goal_tolerance, sim.skill.goal_tolerance);
  EXPECT_DOUBLE_EQ(trial.cameras.overhead_latency, 0.12);
  EXPECT_DOUBLE_EQ(trial.cameras.overhead_fps, 15.0);
  EXPECT_DOUBLE_EQ(trial.cameras.onboard_fps, 7.0);
  EXPECT_DOUBLE_EQ(s.trial.control_dt, 1.0 / 20.0) << "the control period is the scene's sim.control_rate";
  // The protocol's own: the plan and the limits.
  EXPECT_EQ(trial.session.goal, path.back());
  ASSERT_TRUE(trial.session.object_radius.has_value());
  EXPECT_DOUBLE_EQ(*trial.session.object_radius, box.bounding_radius);
  EXPECT_DOUBLE_EQ(trial.session.time_limit, s.trial.time_limit);
  EXPECT_FALSE(trial.session.log_states);
}

// An eval: key still overrides the scene's value for the trials alone.
TEST(EvalSweepScene, AnEvalKeyOverridesTheScenesValue) {
  const fs::path file = writeScene("override", "robot: {safety: {state_timeout: 0.45, max_linear_accel: 0.5}}\n"
                                               "eval: {stale_timeout: 0.2, safety: {max_linear_accel: 0.4}}\n");
  SweepOptions o = visionSweep(file);
  o.sensing = "noisy";
  const Sweep s = prepareSweep(o);
  const Path path = protocolPath("straight");
  const pipeline::SessionSetup trial = trialSessionSetup(path, s.objects.at(0), s.trial);
  EXPECT_DOUBLE_EQ(trial.session.stale_timeout, 0.2);
  EXPECT_DOUBLE_EQ(trial.safety.state_timeout, 0.2);
  EXPECT_DOUBLE_EQ(trial.safety.max_linear_accel, 0.4);
  EXPECT_DOUBLE_EQ(trial.session.monitor.deceleration, 0.4);
}
