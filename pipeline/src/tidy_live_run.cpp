#include "pipeline/tidy_live_run.hpp"

#include <spdlog/spdlog.h>

#include "core/camera_info.hpp"
#include "core/errors.hpp"
#include "perception/frame_source.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/recording.hpp"
#include "pipeline/sim_server_cameras.hpp"
#include "pipeline/tidy_live_sensing.hpp"
#include "pipeline/tidy_live_world.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_room_camera.hpp"

namespace cp::pipeline {

int runLiveTidy(const Scene& given, const LiveTidyOptions& opts, const std::filesystem::path& out_dir) {
  // Against a sim-server, `sim` cameras are the streams it lists.
  Scene scene = given;
  useSimServerCameras(scene);
  const TidyRoom room = tidyRoomOfScene(scene);
  checkTidyGoals(room);
  if (scene.robot.driver != "robotino_rest")
    throw InputError(scene.file.string() + ": robot.driver: '" + scene.robot.driver +
                     "': a room is tidied live over REST only (robotino_rest, or --robot-url URL)");
  const CameraSection& camera = roomOverheadCamera(scene, "run");
  if (camera.source == "sim")
    throw InputError(scene.file.string() + ": camera.source: 'sim' has no live camera (use corridor_push tidy, or "
                     "--robot-url URL of a running sim-server, which lists its cameras)");

  // The camera first: one that cannot be opened is the first cause,
  // reported before the robot's link is made.
  perception::FrameSourceOptions fo;
  fo.timeout = 0.1;  // short, so a stalled camera gives stale ticks and the loop keeps stopping the robot
  fo.limits = perception::FrameLimits::forDecimation(scene.perception.detector.decimate)
                  .withCamera(loadCameraIntrinsics(camera.intrinsics));
  const std::unique_ptr<perception::FrameSource> frames = perception::openFrameSource(camera.source, fo);

  // A reused --out keeps no earlier recording claiming this run's footage.
  clearPushOutputs(out_dir);
  // One recording of the whole run, as `run` makes of one push: the room's
  // overhead camera (the only one the room reads) paces it, each frame
  // stamped with its arrival, its latency recorded beside. Made before the
  // world, so that it is closed (recording.yaml final) after the robot's
  // stop on every way out.
  std::unique_ptr<Recorder> recorder;
  if (opts.record) {
    RecordingLayout layout = sceneRecordingLayout(scene, RecordingClock::Camera, 30.0, 30.0);
    const int entry = static_cast<int>(&camera - scene.cameras.data());
    std::erase_if(layout.cameras, [entry](const RecordedCamera& c) { return c.entry != entry; });
    checkRecordingSpace(out_dir, *opts.record, layout);
    recorder = std::make_unique<Recorder>(out_dir, layout, WhenBehind::Drop, *opts.record);
  }

  LiveTidyWorld world(scene, room);
  LiveTidySensing sensing(scene, room, world, *frames, opts.wait_timeout, recorder.get());
  TidyOptions tidy = opts.tidy;
  tidy.run.observers.push_back(&sensing.watch());
  tidy.look_faults_in_result = true;
  tidy.robot_kind = scene.robot.driver;
  spdlog::info("run: a room of {} object(s), camera {}, robot {} {}, {}", room.objects.size(), frames->describe(),
               scene.robot.driver, scene.robot.rest.url, recorder ? "recorded into " + out_dir.string() : "not recorded");
  try {
    const TidyResult r = runTidyIn(world, sensing, scene, room, tidy, out_dir);
    return exitCodeOf(r);
  } catch (const RuntimeFault& e) {
    // A fault outside the pushes and the looks: stop first, then report
    // (the world waits for the zero as it goes).
    world.robot().stop();
    spdlog::error("run: stopped on a runtime fault: {}", e.what());
    return kExitRuntimeFault;
  }
}

}  // namespace cp::pipeline
