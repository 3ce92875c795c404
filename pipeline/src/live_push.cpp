#include "pipeline/live_push.hpp"

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"
#include "pipeline/camera_state_source.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/mover_replan.hpp"
#include "pipeline/battery_watch.hpp"
#include "pipeline/odometry_watch.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/replay_state_source.hpp"
#include "pipeline/session_setup.hpp"
#include "pipeline/sim_server_cameras.hpp"
#include "planning/map_io.hpp"
#include "robot_io/dead_man_switch.hpp"
#include "robot_io/robotino_rest.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/sim_driver.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

namespace {

/// A driver that moves nothing: replay (open loop) and `robot.driver: none`.
std::unique_ptr<robot_io::Driver> makeNullDriver() {
  return robot_io::makeCallbackDriver([](const Twist2&) {}, [] { return std::optional<robot_io::Odometry>{}; },
                                      [] { return false; });
}

void setBackgroundImage(VisionTracker& tracker, const std::filesystem::path& file) {
  if (file.empty()) return;
  const cv::Mat bg = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (bg.empty()) throw InputError(file.string() + ": cannot read background image");
  tracker.setBackground(bg);
}

}  // namespace

int runLivePush(const Scene& given, const LiveRunOptions& opts, const std::filesystem::path& out_dir) {
  // Against a sim-server, `sim` cameras are the streams it lists.
  Scene scene = given;
  useSimServerCameras(scene);
  SessionOverrides overrides;
  overrides.wait_timeout = opts.wait_timeout;
  overrides.settle_time = 0.0;  // no world to run: the judge takes the last estimate
  const SessionSetup setup = sessionSetup(scene, overrides);
  const SessionParams& sp = setup.session;
  clearPushOutputs(out_dir);
  for (const CameraSection& c : scene.cameras)
    if (c.source == "sim")
      throw InputError(scene.file.string() + ": camera.source: 'sim' has no live camera (use corridor_push sim, or "
                       "--robot-url URL of a running sim-server, which lists its cameras)");
  const OccupancyGrid map = planning::loadMap(scene.map);
  planning::Planner planner(map, scene.planner);
  const std::string controller_name = controllerName(scene, opts.run);
  auto controller = control::makeController(controller_name, setup.skill);

  // The cameras first: one that cannot be opened is the first cause, reported
  // before the robot's link (which starts polling, and warning, at once) is
  // made. The robot has not been sent anything yet.
  perception::FrameSourceOptions fo;
  fo.timeout = 0.1;  // short, so a stalled camera gives stale ticks and the loop keeps stopping the robot
  // With two cameras the overhead one paces the loop, the onboard one is
  // read beside it; both are recorded.
  const CameraSection& first = scene.fixedCameras().empty() ? scene.cameras.front() : *scene.fixedCameras().front();
  const CameraSection* second = scene.cameras.size() > 1 ? scene.onboardCamera() : nullptr;
  fo.limits = perception::FrameLimits::forDecimation(first.onboard() ? 1.0 : scene.perception.detector.decimate)
                  .withCamera(loadCameraIntrinsics(first.intrinsics));
  std::unique_ptr<perception::FrameSource> frames, frames2;
  frames = perception::openFrameSource(first.source, fo);
  if (second) {
    // The second camera (the other mount) is read hardly waiting (a
    // millisecond: the HTTP source refuses no wait at all): the first one
    // paces the loop.
    perception::FrameSourceOptions fo2 = fo;
    fo2.timeout = 1e-3;
    fo2.limits = perception::FrameLimits::forDecimation(1.0).withCamera(loadCameraIntrinsics(second->intrinsics));
    frames2 = perception::openFrameSource(second->source, fo2);
  }
  // Further fixed cameras (a wall camera, a second overhead one): read
  // beside the first the same way, fused, not recorded.
  const std::vector<const CameraSection*> fixed = scene.fixedCameras();
  std::vector<std::unique_ptr<perception::FrameSource>> more_fixed;
  for (std::size_t i = 1; i < fixed.size(); ++i) {
    perception::FrameSourceOptions fo3 = fo;
    fo3.timeout = 1e-3;
    fo3.limits = perception::FrameLimits::forDecimation(scene.perception.detector.decimate)
                     .withCamera(loadCameraIntrinsics(fixed[i]->intrinsics));
    more_fixed.push_back(perception::openFrameSource(fixed[i]->source, fo3));
  }

  // The dead-man switch outlives the driver: should this process die
  // (SIGSEGV, abort, OOM kill), its supervisor still sends the robot zeros.
  std::unique_ptr<robot_io::DeadManSwitch> deadman;
  std::unique_ptr<robot_io::Driver> driver;
  if (scene.robot.driver == "robotino_rest") {
    deadman = robot_io::armDeadManSwitch(scene.robot.rest);
    driver = robot_io::makeRobotinoRest(scene.robot.rest);
  }
  else if (scene.robot.driver == "none") driver = makeNullDriver();
  else throw InputError(scene.file.string() + ": robot.driver: '" + scene.robot.driver +
                        "' cannot be driven live (robotino_rest | none; use corridor_push sim for the simulator)");
  robot_io::StopGuard guard({driver.get()});
  robot_io::SafetyLayer safety(*driver, setup.safety);

  auto tracker = makeVisionTracker(scene);
  std::unique_ptr<Recorder> recorder;
  if (opts.record) {
    // The first camera's frames pace the loop (and its replay); each camera's
    // stamps are its arrivals, its latency recorded beside them.
    const RecordingLayout layout = sceneRecordingLayout(scene, RecordingClock::Camera, 30.0, 30.0);
    checkRecordingSpace(out_dir, *opts.record, layout);
    recorder = std::make_unique<Recorder>(out_dir, layout, WhenBehind::Drop, *opts.record);
  }
  CameraSourceParams csp;
  csp.latency = first.latency;
  CameraStateSource source(*frames, *tracker, driver.get(), recorder.get(), csp);
  if (frames2) source.setSecondCamera(frames2.get(), second->latency);
  for (std::size_t i = 1; i < fixed.size(); ++i) source.addFixedCamera(more_fixed[i - 1].get(), i, fixed[i]->latency);

  PushSession session(sp, planOnMap(map, planner, scene.robot_radius, scene.corridor), *controller, safety);
  session.setReplan(replanOnMap(map, scene.planner, scene.robot_radius, scene.corridor, scene.monitor.replan_inflation));
  PushRun run(opts.run, scene, out_dir, 30.0, WhenBehind::Drop);  // live: never lose time for a video
  // Odometry that jumps, runs backwards or freezes while the robot is driven
  // is not believed: a fault (robot_io/odometry_plausibility.hpp).
  OdometryWatch odometry_watch(robot_io::plausibilityFor(setup.safety), driverOdometryFeed(*driver));
  session.addObserver(&odometry_watch);
  BatteryWatch battery_watch(*driver);
  session.addObserver(&battery_watch);
  robot_io::Driver* d = driver.get();
  robot_io::DeadManSwitch* dm = deadman.get();
  run.attach(session, safety, [d, dm, &odometry_watch]() -> std::optional<std::string> {
    if (d->state() == robot_io::ConnectionState::Failed) return "robot unreachable: " + d->lastError();
    // A lost supervisor could zero nothing should we die: stop now (exit 3).
    if (dm)
      if (auto lost = dm->check()) return lost;
    return odometry_watch.fault();
  });
  run.watchRobot(*driver, scene.robot.driver);
  session.setOverlay([&tracker](cv::Mat& f, const Corridor* c, const TickState& st, const control::SkillOutput* o) {
    tracker->drawOverlay(f, c, st, o);
  });
  spdlog::info("run: camera {}, robot {} {}, controller {}", frames->describe(), scene.robot.driver,
               scene.robot.rest.url, controller_name);
  const SessionResult r = session.run(source);
  if (driver->stopAndWait(scene.robot.rest.request_timeout + 0.1) && deadman) deadman->disarm();
  spdlog::log(r.runtime_fault ? spdlog::level::err : spdlog::level::info,
              "run: {} ({}), {}, {} camera frames refused, outputs in {}",
              r.runtime_fault ? "stopped on a runtime fault" : r.delivered ? "delivered" : "not delivered", r.reason,
              outcomeText(r), frames->droppedFrames(), out_dir.string());
  return exitCodeOf(r);
}

int runReplay(const Scene& scene, const ReplayOptions& opts, const std::filesystem::path& out_dir) {
  // The recording decides when the push ends: no wait, no limit, no world to settle.
  SessionOverrides overrides;
  overrides.wait_timeout = 1e9;
  overrides.time_limit = 1e9;
  overrides.settle_time = 0.0;
  const SessionSetup setup = sessionSetup(scene, overrides);
  const SessionParams& sp = setup.session;
  clearPushOutputs(out_dir);
  const OccupancyGrid map = planning::loadMap(scene.map);
  planning::Planner planner(map, scene.planner);
  auto controller = control::makeController(controllerName(scene, opts.run), setup.skill);
  auto driver = makeNullDriver();
  robot_io::SafetyLayer safety(*driver, setup.safety);

  RecordingInput input = openRecording(scene, opts.video, opts.odometry);
  auto tracker = makeVisionTracker(scene);
  std::filesystem::path background = opts.background;
  if (background.empty() && std::filesystem::exists(input.dir / "background.png")) background = input.dir / "background.png";
  setBackgroundImage(*tracker, background);
  const std::string what = input.describe;
  // The recorded odometry is checked as live odometry is, against the
  // commands the replayed controller gives (those the recorded one gave).
  OdometryWatch odometry_watch(robot_io::plausibilityFor(setup.safety), recordedOdometryFeed(input.odometry));
  ReplayStateSource source(std::move(input.cameras), *tracker, std::move(input.odometry), input.clock);

  PushSession session(sp, planOnMap(map, planner, scene.robot_radius, scene.corridor), *controller, safety);
  session.setReplan(replanOnMap(map, scene.planner, scene.robot_radius, scene.corridor, scene.monitor.replan_inflation));
  session.addObserver(&odometry_watch);
  PushRun run(opts.run, scene, out_dir, 30.0, WhenBehind::Wait);  // no clock to keep: the videos keep every frame
  run.attach(session, safety, [&odometry_watch] { return odometry_watch.fault(); });
  session.setOverlay([&tracker](cv::Mat& f, const Corridor* c, const TickState& st, const control::SkillOutput* o) {
    tracker->drawOverlay(f, c, st, o);
  });
  spdlog::info("replay: {} (odometry: {}, background: {})", what,
               input.odometry_file.empty() ? "none" : input.odometry_file.string(),
               background.empty() ? "none" : background.string());
  const SessionResult r = session.run(source);
  spdlog::info("replay: {} frames, push would have ended {} ({}); outputs in {}", tracker->framesProcessed(),
               r.end_state, r.reason, out_dir.string());
  if (const auto& implausible = odometry_watch.fault()) {
    spdlog::error("replay: {}: {}", input.odometry_file.string(), *implausible);
    return kExitRuntimeFault;
  }
  return r.runtime_fault && tracker->framesProcessed() == 0 ? kExitBadInput : kExitOk;
}

}  // namespace cp::pipeline
