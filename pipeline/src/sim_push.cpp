#include "pipeline/sim_push.hpp"

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/mover_replan.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/session_setup.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/sim_driver.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

int runSimulatedPush(const Scene& scene, const SimRunOptions& opts, const std::filesystem::path& out_dir) {
  const std::string sensing = opts.sensing.empty() ? scene.sim.sensing : opts.sensing;
  if (sensing != "vision" && sensing != "noisy" && sensing != "perfect")
    throw InputError("--sensing: must be vision, noisy or perfect (got '" + sensing + "')");
  // The simulated push's own limit: sim.time_limit of simulated time.
  SessionOverrides overrides;
  overrides.time_limit = scene.sim.time_limit;
  const SessionSetup setup = sessionSetup(scene, overrides);
  clearPushOutputs(out_dir);

  const bool vision = sensing == "vision";
  auto room = makeSimulatedRoom(scene, vision);
  sim::World& world = *room->world;
  planning::Planner planner(room->map, scene.planner);
  const std::string controller_name = controllerName(scene, opts.run);
  auto controller = control::makeController(controller_name, setup.skill);

  auto driver = worldDriver(world);
  robot_io::StopGuard guard({driver.get()});
  robot_io::SafetyLayer safety(*driver, setup.safety);

  const double dt = 1.0 / scene.sim.control_rate;
  std::unique_ptr<SimStateSource> source;
  std::unique_ptr<VisionTracker> tracker;
  std::unique_ptr<Recorder> recorder;
  if (vision) {
    tracker = makeVisionTracker(scene);
    cv::Mat background;
    // Each fixed camera's own background (the first one's is recorded).
    const std::vector<sim::OverheadRenderer*> fixed = room->fixedRenderers();
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const cv::Mat b = fixed[i]->renderBackground();
      tracker->setBackground(i, b);
      if (i == 0) background = b;
    }
    source = std::make_unique<SimStateSource>(world, dt, fixed, room->onboard.get(), *tracker);
    source->applySceneCameras(scene);
    if (opts.record) {
      // Lockstep: one odometry sample per tick paces the replay; each frame
      // is stamped with its arrival and the camera's latency recorded, as
      // live. The push cannot outlast its time limit.
      const RecordingLayout layout =
          sceneRecordingLayout(scene, RecordingClock::Odometry, scene.sim.control_rate, scene.sim.onboard_fps);
      checkRecordingSpace(out_dir, *opts.record, layout, std::min(3600.0, scene.sim.time_limit));
      // The overhead background, for replaying the recording's footprint.
      if (!background.empty() && !cv::imwrite((out_dir / "background.png").string(), background))
        throw InputError((out_dir / "background.png").string() + ": cannot write");
      recorder = std::make_unique<Recorder>(out_dir, layout, WhenBehind::Wait, *opts.record);
      source->setRecorder(recorder.get());
    }
  } else {
    std::unique_ptr<sim::SensingModel> model = sensing == "perfect"
                                                   ? sim::makePerfectSensing()
                                                   : sim::makeNoisySensing(scene.sim.noise, scene.sim.seed);
    source = std::make_unique<SimStateSource>(world, dt, std::move(model));
    // The movers get the noise the object gets, from a stream of their own.
    if (sensing == "noisy") source->setMoverNoise(scene.sim.noise.position_sigma, scene.sim.seed + 0x6d6f766572ULL);
  }

  PushSession session(setup.session, planOnMap(room->map, planner, scene.robot_radius, scene.corridor), *controller, safety);
  session.setReplan(
      replanOnMap(room->map, scene.planner, scene.robot_radius, scene.corridor, scene.monitor.replan_inflation));
  // Lockstep: no clock to keep, so the videos keep every frame.
  PushRun run(opts.run, scene, out_dir, scene.sim.control_rate, WhenBehind::Wait);
  run.attach(session, safety, nullptr);
  run.watchRobot(*driver, "simulated");
  if (tracker) {
    session.setOverlay([&tracker](cv::Mat& frame, const Corridor* c, const TickState& st,
                                  const control::SkillOutput* out) { tracker->drawOverlay(frame, c, st, out); });
  }
  spdlog::info("sim: scene {}, object {}, controller {}, sensing {}", scene.file.string(), room->object->name,
               controller_name, sensing);
  const SessionResult r = session.run(*source);
  spdlog::info("sim: {} after {:.1f} s, {}, corridor {} (outputs in {})",
               r.delivered ? "delivered" : "not delivered", r.time_s, outcomeText(r),
               r.corridor_violated ? "violated" : "kept", out_dir.string());
  return exitCodeOf(r);
}

}  // namespace cp::pipeline
