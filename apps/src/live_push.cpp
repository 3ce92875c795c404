#include "live_push.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <cstdlib>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"
#include "live_state_source.hpp"
#include "perception/floor_pose.hpp"
#include "planning/map_io.hpp"
#include "planning/planner.hpp"
#include "push_session.hpp"
#include "robot_io/robotino_rest.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/sim_driver.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::app {

namespace {

/// A driver that moves nothing: replay (open loop) and `robot.driver: none`.
std::unique_ptr<robot_io::Driver> makeNullDriver() {
  return robot_io::makeCallbackDriver([](const Twist2&) {}, [] { return std::optional<robot_io::Odometry>{}; },
                                      [] { return false; });
}

std::unique_ptr<VisionTracker> makeTracker(const Scene& scene) {
  const CameraIntrinsics intrinsics = loadCameraIntrinsics(scene.camera.intrinsics);
  std::optional<perception::FloorCalibration> floor;
  if (scene.camera.floor) floor = perception::loadFloorCalibration(*scene.camera.floor);
  VisionParams vp;
  vp.robot_radius = scene.robot_radius;
  vp.configured_object_radius = scene.object_radius;
  return std::make_unique<VisionTracker>(intrinsics, scene.tags, floor, vp);
}

void setBackgroundImage(VisionTracker& tracker, const std::filesystem::path& file) {
  if (file.empty()) return;
  const cv::Mat bg = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (bg.empty()) throw InputError(file.string() + ": cannot read background image");
  tracker.setBackground(bg);
}

SessionParams sessionParams(const Scene& scene, double wait_timeout) {
  if (!scene.goal) throw InputError(scene.file.string() + ": goal: missing (or pass --goal X Y)");
  SessionParams sp;
  sp.goal = *scene.goal;
  sp.robot_radius = scene.robot_radius;
  sp.object_radius = scene.object_radius;
  sp.goal_tolerance = scene.goal_tolerance;
  sp.stale_timeout = scene.robot.safety.state_timeout;
  sp.wait_timeout = wait_timeout;
  return sp;
}

}  // namespace

int runLivePush(const Scene& scene, const LiveRunOptions& opts, const std::filesystem::path& out_dir) {
  const SessionParams sp = sessionParams(scene, opts.wait_timeout);
  if (scene.camera.mount != "overhead")
    throw InputError(scene.file.string() + ": camera.mount: 'onboard' is not wired into run yet (perception has the "
                     "geometry, the scene has no key for the camera's pose on the robot); use an overhead camera");
  if (scene.camera.source == "sim")
    throw InputError(scene.file.string() + ": camera.source: 'sim' has no live camera (use corridor_push sim)");
  const OccupancyGrid map = planning::loadMap(scene.map);
  planning::Planner planner(map, planning::PlannerParams{});
  auto controller = control::makeController(opts.controller, scene.skill);

  std::unique_ptr<robot_io::Driver> driver;
  if (scene.robot.driver == "robotino_rest") driver = robot_io::makeRobotinoRest(scene.robot.rest);
  else if (scene.robot.driver == "none") driver = makeNullDriver();
  else throw InputError(scene.file.string() + ": robot.driver: '" + scene.robot.driver +
                        "' cannot be driven live (robotino_rest | none; use corridor_push sim for the simulator)");
  robot_io::StopGuard guard({driver.get()});
  robot_io::SafetyLayer safety(*driver, scene.robot.safety);

  perception::FrameSourceOptions fo;
  fo.timeout = 0.1;  // short, so a stalled camera gives stale ticks and the loop keeps stopping the robot
  std::unique_ptr<perception::FrameSource> frames;
  try {
    frames = perception::openFrameSource(scene.camera.source, fo);
  } catch (...) {
    driver->stop();
    throw;
  }
  auto tracker = makeTracker(scene);
  Recorder recorder(out_dir, 30.0, WhenBehind::Drop);
  LiveStateSource source(*frames, *tracker, driver.get(), &recorder, LiveSourceParams{});

  PushSession session(sp, map, planner, *controller, safety, out_dir);
  session.setStopRequest([] { return robot_io::StopGuard::stopRequested(); });
  session.setOverlay([&tracker](cv::Mat& f, const Corridor* c, const TickState& st, const control::SkillOutput* o) {
    tracker->drawOverlay(f, c, st, o);
  });
  robot_io::Driver* d = driver.get();
  session.setFaultCheck([d]() -> std::optional<std::string> {
    if (d->state() == robot_io::ConnectionState::Failed) return "robot unreachable: " + d->lastError();
    return std::nullopt;
  });
  const bool show = !opts.headless && std::getenv("DISPLAY") != nullptr;
  if (show) {
    session.setViewer([](const cv::Mat& frame) {
      cv::imshow("corridor_push", frame);
      const int key = cv::waitKey(1);
      return key != 'q' && key != 27;
    });
  }
  spdlog::info("run: camera {}, robot {} {}, controller {}", frames->describe(), scene.robot.driver,
               scene.robot.rest.url, opts.controller);
  const SessionResult r = session.run(source);
  driver->stop();
  if (show) cv::destroyAllWindows();
  spdlog::info("run: {} ({}), final error {:.3f} m, outputs in {}", r.delivered ? "delivered" : "not delivered",
               r.reason, r.final_error_m, out_dir.string());
  if (r.runtime_fault) return kExitRuntimeFault;
  return r.delivered ? kExitOk : kExitTaskFailed;
}

int runReplay(const Scene& scene, const ReplayOptions& opts, const std::filesystem::path& out_dir) {
  SessionParams sp = sessionParams(scene, 1e9);
  sp.time_limit = 1e9;
  sp.realtime = false;  // no clock to keep: the videos keep every frame
  const OccupancyGrid map = planning::loadMap(scene.map);
  planning::Planner planner(map, planning::PlannerParams{});
  auto controller = control::makeController(opts.controller, scene.skill);
  auto driver = makeNullDriver();
  robot_io::SafetyLayer safety(*driver, scene.robot.safety);

  auto frames = perception::openVideoFile(opts.video);
  std::filesystem::path odom_file = opts.odometry;
  if (odom_file.empty() && std::filesystem::exists(opts.video.parent_path() / "odometry.csv"))
    odom_file = opts.video.parent_path() / "odometry.csv";
  std::vector<std::pair<double, std::array<double, 7>>> odometry;
  if (!odom_file.empty()) odometry = loadOdometryCsv(odom_file);
  auto tracker = makeTracker(scene);
  setBackgroundImage(*tracker, opts.background);
  LiveStateSource source(*frames, *tracker, std::move(odometry));

  PushSession session(sp, map, planner, *controller, safety, out_dir);
  session.setInputEndIsNormal(true);
  session.setOverlay([&tracker](cv::Mat& f, const Corridor* c, const TickState& st, const control::SkillOutput* o) {
    tracker->drawOverlay(f, c, st, o);
  });
  int frames_done = 0;
  session.setStopRequest([&frames_done] {
    if (++frames_done % 300 == 0) spdlog::info("replay: {} frames", frames_done);
    return false;
  });
  spdlog::info("replay: {} (odometry: {})", frames->describe(), odom_file.empty() ? "none" : odom_file.string());
  const SessionResult r = session.run(source);
  spdlog::info("replay: {} frames, push would have ended {} ({}); outputs in {}", tracker->framesProcessed(),
               r.end_state, r.reason, out_dir.string());
  return r.runtime_fault && tracker->framesProcessed() == 0 ? kExitBadInput : kExitOk;
}

}  // namespace cp::app
