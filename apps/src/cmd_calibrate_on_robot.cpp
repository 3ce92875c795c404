// `corridor_push calibrate on-robot` (docs/cli.md): an onboard camera's pose
// on the robot from anchor tags seen at known robot poses, given as --view
// images or taken live (calib::collectLiveViews with the robot's odometry);
// writes on_robot.yaml and the check images, and prints the scene line.
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "calib/atomic_image.hpp"
#include "calib/live_views.hpp"
#include "calib/robot_pose_text.hpp"
#include "calibrate_commands.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/robotino_client.hpp"

namespace cp::app {
namespace {

/// The live views, after their options are checked: frames from --camera,
/// poses from --robot-url's odometry.
void takeLiveViews(const OnRobotOptions& o, const CameraIntrinsics& intrinsics, calib::OnRobotCalibrator& calibrator,
                   const std::filesystem::path& out, std::vector<cv::Mat>& frames) {
  calib::LiveViewParams p;
  const auto origin = calib::parsePoseText(o.odometry_origin, "--odometry-origin");
  if (!origin) throw InputError("--odometry-origin '" + o.odometry_origin + "': expected x,y,yaw (m, rad or NNdeg)");
  if (o.live_views < 1) throw InputError("--views: must be >= 1");
  if (!(o.settle >= 0.1 && o.settle <= 60.0)) throw InputError("--settle: must be in 0.1..60 s");
  if (!(o.timeout > 0.0)) throw InputError("--timeout: must be > 0 s");
  p.odometry_origin = *origin;
  p.views = o.live_views;
  p.settle = o.settle;
  p.timeout = o.timeout;
  perception::FrameSourceOptions fo;
  fo.limits = perception::FrameLimits{}.withCamera(intrinsics);
  const auto source = perception::openFrameSource(o.camera, fo);
  robot_io::RobotinoClient robot(robot_io::parseRobotinoUrl(o.robot_url), robot_io::ClientParams{});
  const calib::OdometryPoll odometry = [&robot](std::string& error) -> std::optional<Pose2> {
    const auto odom = robot.getOdometry(error);
    if (!odom) return std::nullopt;
    return Pose2{odom->x, odom->y, odom->phi};
  };
  calib::collectLiveViews(p, *source, odometry, "--robot-url " + o.robot_url, calibrator, out, frames);
}

/// The camera's intrinsics: --intrinsics, else the scene's onboard camera's.
std::filesystem::path intrinsicsFile(const OnRobotOptions& o, const YamlReader& scene) {
  if (!o.intrinsics.empty()) return o.intrinsics;
  // The camera on the robot: `camera:`, or the onboard one of `cameras:`.
  if (!scene.has("camera") && !scene.has("cameras"))
    throw InputError(scene.where("camera.intrinsics") + ": missing; pass --intrinsics camera.yaml");
  const YamlReader camera = pipeline::sceneCameraEntry(scene, "onboard");
  if (!camera.has("intrinsics")) throw InputError(camera.where("intrinsics") + ": missing; pass --intrinsics camera.yaml");
  return camera.getPath("intrinsics");
}

}  // namespace

int runCalibrateOnRobot(const OnRobotOptions& o) {
  if (o.common.config.empty()) throw InputError("--config: the scene file (with its tags.anchors) is required");
  const bool live = !o.camera.empty() || !o.robot_url.empty();
  if (live && (o.camera.empty() || o.robot_url.empty()))
    throw InputError("--camera and --robot-url go together: frames from the camera, robot poses from its odometry");
  if (live && !o.views.empty()) throw InputError("give either --view images or --camera with --robot-url, not both");
  if (!live && o.views.empty())
    throw InputError("--view IMAGE:x,y,yaw: give at least one image and the robot's pose when it was taken "
                     "(2 or more poses check each other), or --camera and --robot-url");
  (void)pipeline::loadScene(o.common.config, pipeline::SceneUse::Tool);  // every key, as `sim` checks them
  const auto scene = YamlReader::fromFile(o.common.config);
  const auto layout = perception::loadTagLayout(scene.child("tags"));
  const std::filesystem::path intrinsics_file = intrinsicsFile(o, scene);
  const auto intrinsics = loadCameraIntrinsics(intrinsics_file);
  std::vector<std::pair<std::string, Pose2>> views;
  for (const auto& spec : o.views) views.push_back(calib::parseViewSpec(spec));  // all parsed before any image is read
  calib::OnRobotCalibrator calibrator(layout, intrinsics, o.params);
  const auto out = prepareOutput(o.common, "calibrate-on-robot");
  std::vector<cv::Mat> frames;
  if (live) takeLiveViews(o, intrinsics, calibrator, out, frames);
  for (const auto& [image, pose] : views) {
    frames.push_back(cv::imread(image, cv::IMREAD_COLOR));
    if (frames.back().empty()) throw InputError("--view " + image + ": not a readable image");
    const auto& v = calibrator.addView(frames.back(), pose, image);  // InputError when it shows no anchor
    spdlog::debug("{}: {} anchors", image, v.anchors.size());
  }
  const auto result = calibrator.estimate();
  for (const auto& v : result.views) {
    std::string ids;
    for (int id : v.anchor_ids) ids += (ids.empty() ? "" : ",") + std::to_string(id);
    spdlog::info("  {} (robot at {:.3f}, {:.3f}, {:.4f}): anchors {}, {:.2f} px{}", v.source, v.robot.x, v.robot.y,
                 v.robot.yaw, ids, v.rms_px,
                 v.leave_one_out_px > 0 ? fmt::format(" ({:.2f} px from the others)", v.leave_one_out_px) : "");
  }
  const auto& p = result.on_robot;
  const auto& sd = result.standard_deviation;
  constexpr double deg = 180.0 / M_PI;
  spdlog::info("camera on the robot: x {:.4f} y {:.4f} z {:.4f} m (1-sigma {:.1f}, {:.1f}, {:.1f} mm), roll {:.2f} "
               "pitch {:.2f} yaw {:.2f} deg (1-sigma {:.2f}, {:.2f}, {:.2f}); reprojection {:.2f} px over {} corners",
               p.x, p.y, p.z, 1000 * sd.x, 1000 * sd.y, 1000 * sd.z, deg * p.roll, deg * p.pitch, deg * p.yaw,
               deg * sd.roll, deg * sd.pitch, deg * sd.yaw, result.reprojection_error_px, result.corners);
  for (const auto& w : result.warnings) spdlog::warn("{}", w);
  // The check images are written either way: they show which view is off.
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto check = out / ("on_robot_check_" + std::to_string(i) + ".png");
    calib::writeImageAtomically(check, calibrator.drawResult(frames[i], i, result));
    spdlog::info("wrote {}", check.string());
  }
  if (!result.acceptable()) throw InputError("on-robot calibration refused, on_robot.yaml not written: " + result.refusal);
  const auto file = out / "on_robot.yaml";
  calib::saveOnRobotCalibration(result, intrinsics_file.string(), file);
  spdlog::info("wrote {}; paste the line below under the scene's camera:", file.string());
  std::printf("%s\n", calib::onRobotSceneLine(p).c_str());
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace cp::app
