// `corridor_push calibrate intrinsics|floor|on-robot` (docs/cli.md): the
// options of the three calibrations; each runs in its own file
// (cmd_calibrate_intrinsics.cpp, cmd_calibrate_floor.cpp,
// cmd_calibrate_on_robot.cpp), the calibration itself and its frame and
// odometry loops in calib/.
#include <memory>

#include "calibrate_commands.hpp"
#include "command_registry.hpp"
#include "common_options.hpp"

namespace {

void addSourceOptions(CLI::App& cmd, cp::calib::FrameFeed& s, bool many_images) {
  if (many_images)
    cmd.add_option("--images", s.images, "image files or glob patterns (quote them), e.g. 'shots/*.png'");
  else
    cmd.add_option("--image", s.images, "image file(s) or glob pattern(s), averaged");
  cmd.add_option("--video", s.video, "video file or stream URL");
  cmd.add_option("--camera", s.camera, "live camera device index");
  cmd.add_option("--every", s.every, "video: use every Nth frame");
  cmd.add_option("--max-frames", s.max_frames, "video / camera: read at most this many frames");
}

cp::app::Registration reg{"calibrate", [](CLI::App& parent) -> cp::app::Runner {
  auto* cal = parent.add_subcommand("calibrate", "camera intrinsics, the camera's pose over the floor or on the robot");
  cal->require_subcommand(1);

  auto io = std::make_shared<cp::app::IntrinsicsOptions>();
  auto* in = cal->add_subcommand("intrinsics", "camera intrinsics from chessboard or ChArUco views; writes camera.yaml");
  cp::app::addCommonOptions(*in, io->common, cp::app::kOutOption | cp::app::kHeadlessOption);
  addSourceOptions(*in, io->source, true);
  in->add_option("--board", io->board, "inner corners COLSxROWS (squares minus one)");
  in->add_option("--board-type", io->board_type, "chessboard | charuco");
  in->add_option("--square", io->square, "square edge, metres");
  in->add_option("--marker", io->marker, "ChArUco marker edge, metres (default 0.75 x square)");
  in->add_option("--dictionary", io->dictionary, "ChArUco ArUco dictionary");
  in->add_option("--name", io->name, "camera_name written to camera.yaml");
  in->add_option("--views", io->views, "video / camera: stop after this many informative views");
  in->add_option("--min-views", io->params.min_views, "refuse with fewer usable views");
  in->add_option("--max-rms", io->params.max_rms_px, "refuse above this RMS reprojection error, px");
  in->add_flag("--k3", io->params.estimate_k3, "also estimate k3 (wide-angle lenses)");

  auto fo = std::make_shared<cp::app::FloorOptions>();
  auto* fl = cal->add_subcommand("floor", "the camera's pose over the floor from the scene's anchor tags; writes floor.yaml");
  cp::app::addCommonOptions(*fl, fo->common);
  addSourceOptions(*fl, fo->source, false);
  fl->add_option("--intrinsics", fo->intrinsics, "camera_info YAML (default: the scene's camera.intrinsics)");
  fl->add_option("--frames", fo->params.max_frames, "frames with anchors to average");
  fl->add_option("--max-error", fo->params.max_reprojection_px, "refuse above this RMS reprojection error, px");
  fl->add_option("--max-anchor-error", fo->params.max_anchor_error_px,
                 "refuse when one anchor reprojects worse than this, px");

  auto ro = std::make_shared<cp::app::OnRobotOptions>();
  auto* rb = cal->add_subcommand("on-robot", "an onboard camera's pose on the robot (camera.on_robot) from anchor "
                                             "tags seen at known robot poses; writes on_robot.yaml");
  cp::app::addCommonOptions(*rb, ro->common, cp::app::kConfigOption | cp::app::kOutOption);
  rb->add_option("--view", ro->views,
                 "IMAGE:x,y,yaw, an image and the robot's world pose when it was taken (m, rad or NNdeg); repeat "
                 "for several poses");
  rb->add_option("--intrinsics", ro->intrinsics, "camera_info YAML (default: the scene's camera.intrinsics)");
  rb->add_option("--camera", ro->camera, "live: the onboard camera (URL, e.g. http://ROBOT/cam0, or device index)");
  rb->add_option("--robot-url", ro->robot_url, "live: the Robotino REST server whose odometry gives the robot poses");
  rb->add_option("--odometry-origin", ro->odometry_origin,
                 "live: x,y,yaw, the world pose of the odometry frame (where it was reset)");
  rb->add_option("--views", ro->live_views, "live: views to take");
  rb->add_option("--settle", ro->settle, "live: seconds the robot must stand still before a view");
  rb->add_option("--timeout", ro->timeout, "live: seconds for all views");
  rb->add_option("--max-error", ro->params.max_reprojection_px,
                 "refuse above this RMS reprojection error, px");
  rb->add_option("--max-view-error", ro->params.max_view_error_px,
                 "refuse when one view reprojects worse than this, px");
  rb->add_option("--max-position-sd", ro->params.max_position_sd_m,
                 "refuse when the position is less certain than this (1 sigma), m");
  rb->add_option("--max-angle-sd", ro->params.max_angle_sd_deg,
                 "refuse when roll, pitch or yaw is less certain than this (1 sigma), deg");

  return [in, fl, rb, io, fo, ro]() -> int {
    if (in->parsed()) return cp::app::runCalibrateIntrinsics(*io);
    if (fl->parsed()) return cp::app::runCalibrateFloor(*fo);
    if (rb->parsed()) return cp::app::runCalibrateOnRobot(*ro);
    return cp::kExitBadInput;
  };
}};

}  // namespace
