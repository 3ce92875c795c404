#include "eval/sweep_scene.hpp"

#include <cstdio>

#include "core/errors.hpp"

namespace cp::eval {

SweepScene loadSweepScene(const std::filesystem::path& file, TrialConfig& cfg, ObjectOverrides& objects) {
  SweepScene s;
  // The eval: mapping is read inside loadScene, so that its keys count as
  // the scene's and a misspelt one is refused with the others (its values
  // land on a copy: the scene they patch is not loaded yet) ...
  s.scene = pipeline::loadScene(file, pipeline::SceneUse::Tool, [&](const YamlReader& root) {
    s.cameras = root.has("camera") || root.has("cameras");
    s.tags = root.has("tags");
    TrialConfig checked = cfg;
    ObjectOverrides unused;
    readEvalSection(root.childOrEmpty("eval"), checked, unused);
  });
  // ... and then onto the scene's values: the trial's world, noise and
  // control period default to the scene's sim: ones, the judge's tolerance,
  // the staleness limit and the acceleration limits are the scene's, and an
  // eval: key given overrides each (docs/formats.md).
  cfg.scene = s.scene;
  cfg.world = s.scene.sim.world;
  cfg.noise = s.scene.sim.noise;
  cfg.control_dt = 1.0 / s.scene.sim.control_rate;
  readEvalSection(YamlReader::fromFile(file).childOrEmpty("eval"), cfg, objects);
  // One robot disc: the world's (eval.world.robot_radius, else robot.radius).
  cfg.scene.robot_radius = cfg.world.robot_radius;
  return s;
}

namespace {

std::filesystem::path existingCameraFile(const pipeline::Scene& scene, const pipeline::CameraSection& c) {
  if (!std::filesystem::exists(c.intrinsics))
    throw InputError(scene.file.string() + ": camera (mount " + c.mount + ").intrinsics: file not found: " +
                     c.intrinsics.string());
  return c.intrinsics;
}

}  // namespace

VisionTrialSetup sceneVisionSetup(const SweepScene& s, const std::string& camera) {
  VisionTrialSetup v = embeddedVisionSetup(camera);
  const pipeline::Scene& scene = s.scene;
  if (s.tags) v.tags = scene.tags;
  v.perception = scene.perception;
  v.render = scene.sim.render;
  if (!s.cameras) return v;
  if (const pipeline::CameraSection* c = scene.overheadCamera()) v.intrinsics = existingCameraFile(scene, *c);
  if (const pipeline::CameraSection* c = scene.onboardCamera()) {
    v.onboard_intrinsics = existingCameraFile(scene, *c);
    v.on_robot = c->on_robot;
  }
  return v;
}

std::string visionSetupMarkdown(const VisionTrialSetup& v, const pipeline::CameraTiming& t) {
  char line[160];
  std::string out = "Cameras (--sensing vision):";
  if (v.camera != "onboard") {
    std::snprintf(line, sizeof line, " overhead camera, latency %.3f s", t.overhead_latency);
    out += line;
  }
  if (v.camera != "overhead") {
    std::snprintf(line, sizeof line, "%s onboard camera, latency %.3f s, %.1f Hz", v.camera == "both" ? ";" : "",
                  t.onboard_latency, t.onboard_fps);
    out += line;
  }
  return out + ".\n\n";
}

}  // namespace cp::eval
