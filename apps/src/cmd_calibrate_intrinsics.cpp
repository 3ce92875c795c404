// `corridor_push calibrate intrinsics` (docs/cli.md): chessboard or ChArUco
// views from the frame feed into calib's ViewCollector; writes camera.yaml.
#include <spdlog/spdlog.h>

#include "calib/view_collector.hpp"
#include "calibrate_commands.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"

namespace cp::app {

int runCalibrateIntrinsics(const IntrinsicsOptions& o) {
  calib::requireOneFrameSource(o.source, "--images");
  calib::BoardSpec spec;
  spec.type = calib::parseBoardType(o.board_type);
  calib::parseBoardSize(o.board, spec);
  spec.square = requirePositive(o.square, "--square");
  spec.marker = o.marker;
  spec.dictionary = o.dictionary;
  const auto out = prepareOutput(o.common, "calibrate-intrinsics");
  const calib::BoardDetector detector(spec);
  calib::ViewCollectorParams cp_params;
  cp_params.select_informative = o.source.images.empty();  // the operator chose each image
  cp_params.coverage = o.params.coverage;
  calib::ViewCollector collector(detector, cp_params);
  calib::ViewCollector::Feed last;
  spdlog::info("looking for a {}", spec.describe());
  calib::forEachFrame(
      o.source, o.common.headless, "calibrate intrinsics",
      [&](const cv::Mat& frame, const std::string& src) {
        last = collector.feed(frame, src);
        if (!o.source.images.empty())
          spdlog::info("{}: {}", src, last.view ? std::to_string(last.view->image_points.size()) + " corners"
                                                : std::string("no board"));
        else if (last.accepted)
          spdlog::info("{}: view {} taken, coverage {:.0f}%", src, collector.views().size(),
                       100.0 * collector.coverage());
        return o.source.images.empty() ? static_cast<int>(collector.views().size()) < o.views : true;
      },
      [&](const cv::Mat& frame) {
        cv::Mat shown = frame.clone();
        collector.drawOverlay(shown, last);
        return shown;
      });
  collector.requireBoardSeen(calib::describeFrameSource(o.source));
  const auto result = calib::calibrateIntrinsics(collector.views(), collector.imageSize(), o.params, o.name);
  for (const auto& v : result.views)
    spdlog::info("  {:<40} {}", v.source, v.rejected ? "rejected" : fmt::format("{:.3f} px", v.rms_px));
  spdlog::info("RMS {:.3f} px over {} views (of {}), coverage {:.0f}%", result.rms_px, result.used_views,
               result.views.size(), 100.0 * result.coverage);
  spdlog::info("fx {:.2f} fy {:.2f} cx {:.2f} cy {:.2f} k1 {:.4f} k2 {:.4f} p1 {:.5f} p2 {:.5f} k3 {:.4f}",
               result.camera.fx(), result.camera.fy(), result.camera.cx(), result.camera.cy(), result.camera.D[0],
               result.camera.D[1], result.camera.D[2], result.camera.D[3], result.camera.D[4]);
  for (const auto& w : result.warnings) spdlog::warn("{}", w);
  if (!result.acceptable()) throw InputError("calibration refused, nothing written: " + result.refusal);
  const auto file = out / "camera.yaml";
  saveCameraIntrinsics(result.camera, file);
  spdlog::info("wrote {}", file.string());
  return kExitOk;
}

}  // namespace cp::app
