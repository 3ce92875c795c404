#pragma once
// The scene of `eval --config F`, read as every command reads a scene
// (pipeline::loadScene, every key checked; as a tool's scene: the map, the
// cameras and the tags may be absent, the protocol brings its own world),
// plus its `eval:` mapping. A trial differs from `sim` on the same scene
// only in its plan (the protocol's path and corridor) and its world (the
// protocol's start poses and objects, eval.world): its session comes from
// the scene through pipeline::sessionSetup as `sim`'s does (the skill, the
// judge's tolerance, robot.safety, the collision monitor, the cameras'
// latency and rate), and the cameras (intrinsics, on-robot pose,
// sim.render), the tags and the perception settings are the scene's.
#include <filesystem>
#include <string>

#include "eval/trial_runner.hpp"
#include "eval/vision_rig.hpp"
#include "eval/world_config.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"

namespace cp::eval {

struct SweepScene {
  pipeline::Scene scene;
  bool cameras = false;  ///< the file has `camera:` or `cameras:`
  bool tags = false;     ///< the file has `tags:`
};

/// Loads `file` (cp::InputError naming the file and the key, exit 2) into
/// cfg.scene, and its `eval:` mapping over it (readEvalSection): the
/// judge's tolerance is `eval.goal_tolerance`, else the scene's
/// `goal_tolerance`, the staleness and acceleration limits eval's, else
/// robot.safety's; the world, the noise and the control period are eval's,
/// else the scene's sim.world (robot disc robot.radius), sim.noise and
/// 1 / sim.control_rate.
SweepScene loadSweepScene(const std::filesystem::path& file, TrialConfig& cfg, ObjectOverrides& objects);

/// The cameras of the sweep's vision trials (`camera`: overhead | onboard |
/// both): the embedded ones (embeddedVisionSetup), each replaced by the
/// scene's camera of that mount (intrinsics; onboard: on_robot), the
/// scene's tags when it has them, its perception settings and sim.render
/// (the latency and rate: pipeline::cameraTiming of the scene). A camera file that does not exist is an InputError
/// naming the scene file and the key.
VisionTrialSetup sceneVisionSetup(const SweepScene& s, const std::string& camera);

/// One line of summary.md: the cameras the vision trials used, each with
/// its latency ("overhead camera, latency 0.050 s").
std::string visionSetupMarkdown(const VisionTrialSetup& v, const pipeline::CameraTiming& timing);

}  // namespace cp::eval
