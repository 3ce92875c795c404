#pragma once
// The scene of `eval --config F`, read as every command reads a scene
// (pipeline::loadScene, every key checked; as a tool's scene: the map, the
// cameras and the tags may be absent, the protocol brings its own world),
// plus its `eval:` mapping. A trial differs from `sim` on the same scene
// only in its plan (the protocol's corridor) and its world (the protocol's
// start poses and objects): the skill, the cameras (intrinsics, on-robot
// pose, latency), the tags and the perception settings are the scene's.
#include <filesystem>
#include <string>

#include "eval/trial_runner.hpp"
#include "eval/vision_rig.hpp"
#include "eval/world_config.hpp"
#include "pipeline/scene.hpp"

namespace cp::eval {

struct SweepScene {
  pipeline::Scene scene;
  bool cameras = false;  ///< the file has `camera:` or `cameras:`
  bool tags = false;     ///< the file has `tags:`
};

/// Loads `file` (cp::InputError naming the file and the key, exit 2) and
/// reads its `eval:` mapping into `cfg` and `objects` (readEvalSection).
/// The judge's tolerance is `eval.goal_tolerance`, else the scene's
/// `goal_tolerance`; the skill is the scene's `controller:` (loadScene's
/// skill defaults, applied again for the sweep's limits by prepareSweep).
SweepScene loadSweepScene(const std::filesystem::path& file, TrialConfig& cfg, ObjectOverrides& objects);

/// The cameras of the sweep's vision trials (`camera`: overhead | onboard |
/// both): the embedded ones (embeddedVisionSetup), each replaced by the
/// scene's camera of that mount (intrinsics, latency; onboard: on_robot),
/// the scene's tags when it has them, its perception settings and
/// sim.onboard_fps. A camera file that does not exist is an InputError
/// naming the scene file and the key.
VisionTrialSetup sceneVisionSetup(const SweepScene& s, const std::string& camera);

/// One line of summary.md: the cameras the vision trials used, each with
/// its latency ("overhead camera, latency 0.050 s").
std::string visionSetupMarkdown(const VisionTrialSetup& v);

}  // namespace cp::eval
