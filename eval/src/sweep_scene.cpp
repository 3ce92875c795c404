#include "eval/sweep_scene.hpp"

#include <cstdio>

#include "core/errors.hpp"

namespace cp::eval {

SweepScene loadSweepScene(const std::filesystem::path& file, TrialConfig& cfg, ObjectOverrides& objects) {
  SweepScene s;
  bool eval_tolerance = false;
  s.scene = pipeline::loadScene(file, pipeline::SceneUse::Tool, [&](const YamlReader& root) {
    s.cameras = root.has("camera") || root.has("cameras");
    s.tags = root.has("tags");
    const YamlReader ev = root.childOrEmpty("eval");
    eval_tolerance = ev.has("goal_tolerance");
    // The trial's limits and the world's properties (friction, contact,
    // acceleration limits, sensing noise and latency), docs/formats.md.
    readEvalSection(ev, cfg, objects);
  });
  if (!eval_tolerance) cfg.goal_tolerance = s.scene.goal_tolerance;
  cfg.skill = s.scene.skill;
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
  v.onboard_fps = scene.sim.onboard_fps;
  if (!s.cameras) return v;
  if (const pipeline::CameraSection* c = scene.overheadCamera()) {
    v.intrinsics = existingCameraFile(scene, *c);
    v.latency = c->latency;
  }
  if (const pipeline::CameraSection* c = scene.onboardCamera()) {
    v.onboard_intrinsics = existingCameraFile(scene, *c);
    v.on_robot = c->on_robot;
    v.onboard_latency = c->latency;
  }
  return v;
}

std::string visionSetupMarkdown(const VisionTrialSetup& v) {
  char line[160];
  std::string out = "Cameras (--sensing vision):";
  if (v.camera != "onboard") {
    std::snprintf(line, sizeof line, " overhead camera, latency %.3f s", v.latency);
    out += line;
  }
  if (v.camera != "overhead") {
    std::snprintf(line, sizeof line, "%s onboard camera, latency %.3f s, %.1f Hz", v.camera == "both" ? ";" : "",
                  v.onboard_latency, v.onboard_fps);
    out += line;
  }
  return out + ".\n\n";
}

}  // namespace cp::eval
