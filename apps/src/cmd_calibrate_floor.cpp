// `corridor_push calibrate floor` (docs/cli.md): the overhead camera's pose
// over the floor from the scene's anchor tags (calib's FloorCalibrator over
// the frame feed); writes floor.yaml and floor_check.png.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>

#include "calib/atomic_image.hpp"
#include "calibrate_commands.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/scene.hpp"

namespace cp::app {

int runCalibrateFloor(FloorOptions o) {
  if (o.common.config.empty()) throw InputError("--config: the scene file (with its tags.anchors) is required");
  (void)pipeline::loadScene(o.common.config, pipeline::SceneUse::Tool);  // every key, as `sim` checks them
  const auto scene = YamlReader::fromFile(o.common.config);
  const auto layout = perception::loadTagLayout(scene.child("tags"));
  // The camera over the floor: `camera:`, or the overhead one of `cameras:`.
  const YamlReader camera = pipeline::sceneCameraEntry(scene, "overhead");
  std::filesystem::path intrinsics_file = o.intrinsics;
  if (intrinsics_file.empty()) intrinsics_file = camera.getPath("intrinsics");
  const auto intrinsics = loadCameraIntrinsics(intrinsics_file);
  if (o.source.images.empty() && o.source.video.empty() && o.source.camera < 0) {
    // The scene's own camera: a device index, or a video file / URL.
    const std::string src = camera.get<std::string>("source");
    if (src == "sim") throw InputError(camera.where("source") + ": 'sim' has no frames to calibrate from; "
                                       "pass --image, --video or --camera");
    if (!src.empty() && std::all_of(src.begin(), src.end(), [](unsigned char c) { return std::isdigit(c); }))
      o.source.camera = std::stoi(src);
    else
      o.source.video = src;
  }
  calib::requireOneFrameSource(o.source, "--image");
  calib::FloorCalibrator calibrator(layout, intrinsics, o.params);
  const auto out = prepareOutput(o.common, "calibrate-floor");
  cv::Mat last_frame;
  calib::forEachFrame(
      o.source, o.common.headless, "calibrate floor",
      [&](const cv::Mat& frame, const std::string& src) {
        const int n = calibrator.addFrame(frame, src);
        if (n > 0) last_frame = frame.clone();
        spdlog::debug("{}: {} anchors", src, n);
        return !calibrator.enoughFrames();
      },
      [&](const cv::Mat& frame) { return calibrator.drawLive(frame); });
  const auto result = calibrator.estimate();  // InputError when no anchor was seen
  for (const auto& a : result.anchors)
    spdlog::info("  anchor {:>4}: {} frames, {:.2f} px{}", a.id, a.frames, a.rms_px,
                 a.leave_one_out_px > 0 ? fmt::format(" ({:.2f} px from the others)", a.leave_one_out_px) : "");
  const Eigen::Vector3d p = result.calibration.T_world_camera.translation();
  spdlog::info("camera at ({:.3f}, {:.3f}, {:.3f}) m, reprojection {:.2f} px over {} frames", p.x(), p.y(), p.z(),
               result.calibration.reprojection_error_px, result.frames_used);
  for (const auto& w : result.warnings) spdlog::warn("{}", w);
  // The check image is written either way: it shows which anchor is off.
  const auto check = out / "floor_check.png";
  calib::writeImageAtomically(check, calibrator.drawResult(last_frame, result));
  spdlog::info("wrote {}", check.string());
  if (!result.acceptable()) throw InputError("floor calibration refused, floor.yaml not written: " + result.refusal);
  const auto file = out / "floor.yaml";
  perception::saveFloorCalibration(result.calibration, file);
  spdlog::info("wrote {}", file.string());
  return kExitOk;
}

}  // namespace cp::app
