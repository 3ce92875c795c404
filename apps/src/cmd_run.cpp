// corridor_push run / replay: the live loop and its offline twin.
#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/errors.hpp"
#include "pipeline/live_push.hpp"
#include "pipeline/tidy_live_run.hpp"
#include "pipeline/tidy_replay.hpp"

namespace cp::app {
namespace {

struct RunCli {
  CommonOptions common;
  pipeline::LiveRunOptions run;
  std::vector<double> goal;
  std::string robot_url, camera;
  bool no_record = false;
  std::string record = "compressed";
};

Registration run_reg{"run", [](CLI::App& parent) -> Runner {
  auto o = std::make_shared<RunCli>();
  auto* cmd = parent.add_subcommand("run", "live camera + real robot + map + goal: plan, push, stop");
  addCommonOptions(*cmd, o->common);
  cmd->add_option("--goal", o->goal, "goal X Y (world, metres); default the scene's")->expected(2);
  cmd->add_option("--controller", o->run.run.controller, "default: the scene's controller.type (ours)");
  cmd->add_option("--robot-url", o->robot_url, "override robot.url");
  cmd->add_option("--camera", o->camera, "override camera.source");
  cmd->add_option("--wait", o->run.wait_timeout, "seconds to see robot and object before giving up")
      ->check(finiteInRange(0.1, 3600.0));
  cmd->add_option("--record", o->record,
                  "codec of each camera's video (camera.mkv, camera_onboard.mkv): compressed (H.264, default) | "
                  "lossless (FFV1)");
  cmd->add_flag("--no-record", o->no_record, "do not record the cameras and odometry.csv");
  addConsoleOptions(*cmd, o->run.run.console);
  return [o]() -> int {
    if (o->common.config.empty()) throw InputError("run: --config scene.yaml is required");
    const auto out = prepareOutput(o->common, "run");
    pipeline::Scene scene = pipeline::loadScene(o->common.config);
    if (!o->goal.empty() && !scene.objects.empty())
      throw InputError("--goal: " + o->common.config +
                       " is a room (objects:): each object has its goal or the receptacle");
    if (!o->goal.empty()) {
      scene.goal = Vec2(o->goal[0], o->goal[1]);
      pipeline::requireGoalOnMap(*scene.goal, scene.map, "--goal");
    }
    if (!o->robot_url.empty()) scene.robot.driver = "robotino_rest", scene.robot.rest.url = o->robot_url;
    if (!o->camera.empty()) scene.cameras.front().source = o->camera;
    std::optional<pipeline::RecordCodec> record;
    if (!o->no_record) record = pipeline::parseRecordCodec(o->record, "--record");
    if (!scene.objects.empty()) {
      // A room: every object delivered one after another, the whole run recorded.
      pipeline::LiveTidyOptions tidy;
      tidy.tidy.run = o->run.run;
      tidy.tidy.run.headless = o->common.headless;
      tidy.wait_timeout = o->run.wait_timeout;
      tidy.record = record;
      return pipeline::runLiveTidy(scene, tidy, out);
    }
    pipeline::LiveRunOptions run = o->run;
    run.run.headless = o->common.headless;
    run.record = record;
    return pipeline::runLivePush(scene, run, out);
  };
}};

struct ReplayCli {
  CommonOptions common;
  pipeline::ReplayOptions replay;
  std::vector<double> goal;
  bool no_video = false;
};

Registration replay_reg{"replay", [](CLI::App& parent) -> Runner {
  auto o = std::make_shared<ReplayCli>();
  auto* cmd = parent.add_subcommand("replay", "perception and the controller (open loop) on recorded footage");
  addCommonOptions(*cmd, o->common);
  cmd->add_option("--video", o->replay.video,
                  "a recording (its directory or its camera.mkv: every camera its recording.yaml lists), or any video")
      ->required();
  cmd->add_option("--odometry", o->replay.odometry, "odometry.csv (default: the recording's, beside the video)");
  cmd->add_option("--background", o->replay.background,
                  "image of the empty scene, for the object's radius (default: background.png beside the video)");
  cmd->add_option("--goal", o->goal, "goal X Y; default the scene's")->expected(2);
  cmd->add_option("--controller", o->replay.run.controller, "controller to run open loop");
  cmd->add_flag("--no-video", o->no_video, "do not write overlay.mp4");
  addConsoleOptions(*cmd, o->replay.run.console);
  return [o]() -> int {
    if (o->common.config.empty()) throw InputError("replay: --config scene.yaml is required");
    if (!std::filesystem::exists(o->replay.video))
      throw InputError("--video: " + o->replay.video.string() + ": no such file");
    const auto out = prepareOutput(o->common, "replay");
    pipeline::Scene scene = pipeline::loadScene(o->common.config);
    if (!o->goal.empty() && !scene.objects.empty())
      throw InputError("--goal: " + o->common.config +
                       " is a room (objects:): each object has its goal or the receptacle");
    if (!o->goal.empty()) {
      scene.goal = Vec2(o->goal[0], o->goal[1]);
      pipeline::requireGoalOnMap(*scene.goal, scene.map, "--goal");
    }
    // A room's recording (`run` on a scene with objects:): its perception
    // only, the pushes not replayed (tidy_replay.hpp says why).
    if (!scene.objects.empty()) return pipeline::runRoomReplay(scene, o->replay, out);
    pipeline::ReplayOptions replay = o->replay;
    replay.run.headless = o->common.headless;
    replay.run.overlay_video = !o->no_video;
    return pipeline::runReplay(scene, replay, out);
  };
}};

}  // namespace
}  // namespace cp::app
