#include "sim_push.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <cstdlib>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "planning/map_io.hpp"
#include "planning/planner.hpp"
#include "push_session.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/sim_driver.hpp"
#include "robot_io/stop_guard.hpp"
#include "sim/object_set.hpp"
#include "sim_state_source.hpp"
#include "vision_tracker.hpp"

namespace cp::app {

namespace {

sim::RenderScene renderSceneOf(const perception::TagLayout& tags) {
  sim::RenderScene rs;
  rs.family = tags.family;
  rs.robot_tag = {tags.robot.id, tags.robot.size, tags.robot.height, tags.robot.yaw_offset, tags.robot.offset};
  rs.object_tag = {tags.object.id, tags.object.size, tags.object.height, tags.object.yaw_offset, tags.object.offset};
  for (const auto& a : tags.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
  return rs;
}

/// The scene gives the object's bounding-circle centre; the world wants its body origin.
Pose2 bodyOriginFor(const sim::ObjectSpec& spec, const Pose2& centre_pose) {
  const Vec2 origin = centre_pose.position() - Pose2{0, 0, centre_pose.yaw}.rotateToWorld(spec.bounding_centre);
  return {origin.x(), origin.y(), centre_pose.yaw};
}

bool haveDisplay() { return std::getenv("DISPLAY") != nullptr; }

}  // namespace

int runSimulatedPush(const Scene& scene, const SimRunOptions& opts, const std::filesystem::path& out_dir) {
  const std::string sensing = opts.sensing.empty() ? scene.sim.sensing : opts.sensing;
  if (sensing != "vision" && sensing != "noisy" && sensing != "perfect")
    throw InputError("--sensing: must be vision, noisy or perfect (got '" + sensing + "')");
  if (!scene.goal) throw InputError(scene.file.string() + ": goal: missing (or pass --goal X Y)");

  const OccupancyGrid map = planning::loadMap(scene.map);
  const auto objects = sim::loadObjectSet(scene.sim.objects);
  const sim::ObjectSpec& spec = sim::findObject(objects, scene.sim.object);
  sim::WorldParams wp;
  wp.robot_radius = scene.robot_radius;
  sim::World world(wp, spec, &map, scene.sim.robot_start, bodyOriginFor(spec, scene.sim.object_start), scene.sim.seed);

  planning::PlannerParams pp;
  pp.seed = scene.sim.seed;
  planning::Planner planner(map, pp);
  auto controller = control::makeController(opts.controller, scene.skill);

  auto driver = robot_io::makeCallbackDriver(
      [&world](const Twist2& cmd) { world.setCommand(cmd); },
      [&world]() -> std::optional<robot_io::Odometry> {
        const auto o = world.odometry();
        return robot_io::Odometry{o[0], o[1], o[2], o[3], o[4], o[5], static_cast<long>(o[6]), world.time()};
      },
      [&world] { return world.bumper(); });
  robot_io::StopGuard guard({driver.get()});
  robot_io::SafetyLayer safety(*driver, scene.robot.safety);

  const double dt = 1.0 / scene.sim.control_rate;
  std::unique_ptr<SimStateSource> source;
  std::unique_ptr<sim::OverheadRenderer> renderer;
  std::unique_ptr<VisionTracker> tracker;
  std::unique_ptr<Recorder> recorder;
  const CameraIntrinsics intrinsics = loadCameraIntrinsics(scene.camera.intrinsics);
  if (sensing == "vision") {
    sim::RenderParams rp;
    rp.seed = scene.sim.seed;
    renderer = std::make_unique<sim::OverheadRenderer>(
        intrinsics,
        sim::OverheadRenderer::lookDownFrom(scene.sim.camera_x, scene.sim.camera_y, scene.sim.camera_height,
                                            scene.sim.camera_yaw),
        renderSceneOf(scene.tags), rp);
    renderer->setMap(&map);
    VisionParams vp;
    vp.robot_radius = scene.robot_radius;
    vp.configured_object_radius = scene.object_radius;
    std::optional<perception::FloorCalibration> floor;
    if (scene.camera.floor) floor = perception::loadFloorCalibration(*scene.camera.floor);
    tracker = std::make_unique<VisionTracker>(intrinsics, scene.tags, floor, vp);
    const cv::Mat background = renderer->renderBackground();
    tracker->setBackground(background);
    if (!cv::imwrite((out_dir / "background.png").string(), background))  // for replaying the recording
      throw InputError("--out: cannot write " + (out_dir / "background.png").string());
    recorder = std::make_unique<Recorder>(out_dir, scene.sim.control_rate, WhenBehind::Wait);
    source = std::make_unique<SimStateSource>(
        world, dt, *renderer,
        [&tracker](const cv::Mat& frame, double t, const std::array<double, 7>& odometry, TickState& out) {
          tracker->addOdometry(t, odometry);
          tracker->update(frame, t, t, out);
        });
    if (opts.record_video) source->setRecorder(recorder.get());
  } else {
    std::unique_ptr<sim::SensingModel> model = sensing == "perfect"
                                                   ? sim::makePerfectSensing()
                                                   : sim::makeNoisySensing(sim::NoiseParams{}, scene.sim.seed);
    source = std::make_unique<SimStateSource>(world, dt, std::move(model));
  }

  SessionParams sp;
  sp.goal = *scene.goal;
  sp.robot_radius = scene.robot_radius;
  sp.object_radius = scene.object_radius;
  sp.time_limit = scene.sim.time_limit;
  sp.goal_tolerance = scene.goal_tolerance;
  sp.record_video = opts.record_video;
  sp.realtime = false;  // no clock to keep: the videos keep every frame
  sp.stale_timeout = scene.robot.safety.state_timeout;
  PushSession session(sp, map, planner, *controller, safety, out_dir);
  session.setStopRequest([] { return robot_io::StopGuard::stopRequested(); });
  if (tracker) {
    session.setOverlay([&tracker](cv::Mat& frame, const Corridor* c, const TickState& st,
                                  const control::SkillOutput* out) { tracker->drawOverlay(frame, c, st, out); });
  }
  const bool show = !opts.headless && haveDisplay() && tracker;
  if (show) {
    session.setViewer([](const cv::Mat& frame) {
      cv::imshow("corridor_push", frame);
      const int key = cv::waitKey(1);
      return key != 'q' && key != 27;
    });
  }
  spdlog::info("sim: scene {}, object {}, controller {}, sensing {}", scene.file.string(), spec.name,
               opts.controller, sensing);
  const SessionResult r = session.run(*source);
  if (show) cv::destroyAllWindows();
  spdlog::info("sim: {} after {:.1f} s, final error {:.3f} m, corridor {} (outputs in {})",
               r.delivered ? "delivered" : "not delivered", r.time_s, r.final_error_m,
               r.corridor_violated ? "violated" : "kept", out_dir.string());
  if (r.runtime_fault) return kExitRuntimeFault;
  return r.delivered ? kExitOk : kExitTaskFailed;
}

}  // namespace cp::app
