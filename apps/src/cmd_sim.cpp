// corridor_push sim / demo: the operator's loop on the simulated world.
#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/errors.hpp"
#include "pipeline/live_push.hpp"
#include "pipeline/sim_push.hpp"
#include "pipeline/wall_clock_pacer.hpp"

namespace cp::app {
namespace {

struct SimCliOptions {
  CommonOptions common;
  pipeline::SimRunOptions run;
  std::vector<double> goal;
  bool no_video = false;
  std::string robot_url;
  std::string record;  ///< "" (not asked), compressed or lossless
  std::string camera;  ///< demo: "" | overhead | onboard | both (which embedded scene)
  double speed = -1.0; ///< --speed; negative: not given (1 with --ui, else 0)
};

/// Simulated seconds per wall second: --speed, else real time for an
/// operator watching the console and as fast as possible otherwise.
double simSpeed(const SimCliOptions& o) {
  if (o.speed >= 0.0) return o.speed;
  return o.run.run.console.address.empty() ? 0.0 : 1.0;
}

/// The scene file: --config, else the embedded scene of the demo's --camera.
std::filesystem::path scenePath(const SimCliOptions& o) {
  if (o.camera.empty()) return o.common.config.empty() ? defaultScenePath() : std::filesystem::path(o.common.config);
  if (!o.common.config.empty()) throw InputError("--camera: picks an embedded scene; not with --config");
  if (o.camera == "overhead") return defaultScenePath();
  if (o.camera == "onboard") return pipeline::dataDir() / "scene_onboard.yaml";
  if (o.camera == "both") return pipeline::dataDir() / "scene_fused.yaml";
  throw InputError("--camera: must be overhead, onboard or both (got '" + o.camera + "')");
}

std::optional<pipeline::RecordCodec> recordCodec(const SimCliOptions& o) {
  if (o.record.empty()) return std::nullopt;
  return pipeline::parseRecordCodec(o.record, "--record");
}

int runSim(const SimCliOptions& o, const std::string& name) {
  const auto out = prepareOutput(o.common, name);
  pipeline::Scene scene = pipeline::loadScene(scenePath(o));
  if (!o.goal.empty()) {
    scene.goal = Vec2(o.goal[0], o.goal[1]);
    pipeline::requireGoalOnMap(*scene.goal, scene.map, "--goal");
  }
  if (o.run.run.console.hold && o.run.run.console.address.empty()) throw InputError("--hold: needs --ui");
  if (o.run.run.console.linger_s >= 0.0 && o.run.run.console.address.empty())
    throw InputError("--ui-linger: needs --ui");
  if (o.speed >= 0.0 && !o.robot_url.empty())
    throw InputError("--speed: paces the in-process world; a sim-server (--robot-url) keeps its own clock");
  pipeline::RunOptions run = o.run.run;
  run.headless = o.common.headless || name == "demo";
  run.overlay_video = !o.no_video;
  if (!o.robot_url.empty()) {
    // Against `corridor_push sim-server`: the REST driver, each camera the
    // stream the server lists for its mount (GET /sim/cameras).
    scene.robot.driver = "robotino_rest";
    scene.robot.rest.url = o.robot_url;
    if (pipeline::CameraSection* c = scene.overheadCamera()) c->source = "sim";
    if (pipeline::CameraSection* c = scene.onboardCamera()) c->source = "sim";
    pipeline::LiveRunOptions live;
    live.run = run;
    live.record = recordCodec(o);
    return pipeline::runLivePush(scene, live, out);
  }
  pipeline::WallClockPacer pacer(simSpeed(o));
  run.observers.push_back(&pacer);
  pipeline::SimRunOptions sim = o.run;
  sim.run = run;
  sim.record = recordCodec(o);
  return pipeline::runSimulatedPush(scene, sim, out);
}

void addSimOptions(CLI::App* cmd, SimCliOptions& o) {
  addCommonOptions(*cmd, o.common);
  cmd->add_option("--goal", o.goal, "goal X Y (world, metres)")->expected(2);
  cmd->add_option("--controller", o.run.run.controller,
                  "default: the scene's controller.type (ours) | paper | authors | dipole | lookahead | "
                  "no_compensation | no_adaptation | zeta1");
  cmd->add_option("--sensing", o.run.sensing, "vision | noisy | perfect (default: the scene's)");
  cmd->add_option("--record", o.record,
                  "record the camera (camera.mkv) and odometry for replay: compressed (H.264, the default when "
                  "given without a value) or lossless (FFV1)")
      ->expected(0, 1)
      ->default_str("compressed");
  cmd->add_flag("--no-video", o.no_video, "do not write overlay.mp4");
  cmd->add_option("--speed", o.speed,
                  "simulated seconds per wall second: 1 = real time (the default with --ui), 0 = as fast as "
                  "possible (the default without)")
      ->check(finiteInRange(0.0, 1000.0));
  cmd->add_option("--robot-url", o.robot_url, "drive a running sim-server over HTTP instead of the in-process world");
  addConsoleOptions(*cmd, o.run.run.console);
}

Registration sim_reg{"sim", [](CLI::App& parent) -> Runner {
  auto o = std::make_shared<SimCliOptions>();
  auto* cmd = parent.add_subcommand("sim", "the push loop with the simulated world in place of robot and camera");
  addSimOptions(cmd, *o);
  return [o]() { return runSim(*o, "sim"); };
}};

Registration demo_reg{"demo", [](CLI::App& parent) -> Runner {
  auto o = std::make_shared<SimCliOptions>();
  auto* cmd = parent.add_subcommand(
      "demo", "the embedded scene: plan, push with the rendered camera in the loop, write all outputs");
  addSimOptions(cmd, *o);
  cmd->add_option("--camera", o->camera,
                  "overhead (default: data/scene.yaml) | onboard (a camera on the robot: data/scene_onboard.yaml) | "
                  "both (the two fused: data/scene_fused.yaml)");
  return [o]() { return runSim(*o, "demo"); };
}};

}  // namespace
}  // namespace cp::app
