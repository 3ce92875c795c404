// corridor_push detect: AprilTags in images, a video, a camera or a stream,
// printed per frame, human-readable or as JSON lines (docs/cli.md, docs/formats.md).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "detection_print.hpp"
#include "pipeline/scene.hpp"
#include "core/errors.hpp"
#include "core/logging.hpp"
#include "perception/frame_check.hpp"
#include "perception/frame_source.hpp"
#include "perception/tag_detector.hpp"

namespace {

struct DetectOptions {
  cp::app::CommonOptions common;
  std::vector<std::string> inputs;
  std::string family;
  // Files and still images get the complete search (perception/README.md).
  float decimate = cp::perception::DetectorParams::stillImage().decimate;
  float blur = cp::perception::DetectorParams::stillImage().blur;
  bool no_refine = !cp::perception::DetectorParams::stillImage().refine_edges;
  int threads = 1;
  bool json = false;
  int max_frames = 0;
  double timeout = 2.0;
};

/// The detector's knobs go straight into libapriltag, which crashes on --blur
/// 1000 or --decimate 1000 and silently finds nothing with --threads 100000.
void checkDetectOptions(const DetectOptions& o) {
  cp::app::requireOptionInRange(o.decimate, 1.0, 8.0, "--decimate");
  cp::app::requireOptionInRange(o.blur, -10.0, 10.0, "--blur");
  cp::app::requireOptionInRange(o.threads, 1.0, 64.0, "--threads");
  cp::app::requireOptionInRange(o.max_frames, 0.0, 1e9, "--max-frames");
  cp::app::requireOptionInRange(o.timeout, 0.001, 3600.0, "--timeout");
}

int runDetect(const DetectOptions& o) {
  // Detections go to stdout (JSON lines must stay parseable): logs to stderr.
  spdlog::set_default_logger(spdlog::stderr_color_mt("detect"));
  cp::setupLogging(o.common.log_level);
  checkDetectOptions(o);
  cp::perception::DetectorParams params;
  // The one validating load: a misspelt key anywhere in the scene is refused as by `sim`.
  if (!o.common.config.empty())
    params.family = cp::pipeline::loadScene(o.common.config, cp::pipeline::SceneUse::Tool).tags.family;
  if (!o.family.empty()) params.family = o.family;
  params.decimate = o.decimate;
  params.blur = o.blur;
  params.refine_edges = !o.no_refine;
  params.threads = o.threads;
  const cp::perception::TagDetector detector(params);  // InputError on an unknown family

  cp::perception::FrameSourceOptions fo;
  fo.timeout = o.timeout;
  // Frames too small for this decimation (libapriltag segfaults on them) or
  // absurdly large are dropped by the sources and counted.
  fo.limits = cp::perception::FrameLimits::forDecimation(params.decimate);
  // Open everything first: a bad input fails before any output.
  std::vector<std::pair<std::string, std::unique_ptr<cp::perception::FrameSource>>> sources;
  for (const auto& in : o.inputs) sources.emplace_back(in, cp::perception::openFrameSource(in, fo));

  std::size_t total = 0;
  std::vector<std::string> refused;
  for (auto& [name, src] : sources) {
    // Live sources run until --max-frames (default 30 for them).
    const int limit = o.max_frames > 0 ? o.max_frames : (src->isFinite() ? 0 : 30);
    cp::perception::Frame frame;
    int n = 0;
    long dropped = 0;
    const auto reportDrops = [&] {
      if (src->droppedFrames() == dropped) return;
      spdlog::warn("{}: {} frame(s) dropped ({})", src->describe(), src->droppedFrames() - dropped, src->lastDropReason());
      dropped = src->droppedFrames();
    };
    while ((limit == 0 || n < limit) && src->read(frame)) {
      reportDrops();
      // The sources check every frame already; checked again here because
      // no frame may reach libapriltag unchecked, whoever produced it.
      if (const auto bad = cp::perception::checkFrame(frame.image, fo.limits)) {
        spdlog::warn("{}: frame {} skipped: {}", src->describe(), frame.index, *bad);
        ++n;
        continue;
      }
      const auto dets = detector.detect(frame.image);
      total += dets.size();
      if (o.json)
        std::cout << cp::app::detectionsJson(name, frame.index, dets).dump() << "\n";
      else
        cp::app::printDetections(name, frame.index, dets);
      ++n;
    }
    reportDrops();
    if (!src->isFinite() && n < limit)
      throw cp::RuntimeFault(src->describe() + ": " + (src->lastError().empty() ? "stopped" : src->lastError()));
    if (n == 0) spdlog::warn("{}: no frames", src->describe());
    if (src->isFinite() && dropped > 0) refused.push_back(src->lastDropReason());
  }
  // A file with a frame we refused is bad input (exit 2), reported after the
  // frames that were fine so that one bad image does not hide the others.
  if (!refused.empty())
    throw cp::InputError(std::to_string(refused.size()) + " input(s) with refused frames, last: " + refused.back());
  std::cout.flush();
  spdlog::info("{} detections in {} input(s)", total, sources.size());
  return cp::kExitOk;
}

cp::app::Registration reg{"detect", [](CLI::App& parent) -> cp::app::Runner {
  auto opts = std::make_shared<DetectOptions>();
  CLI::App* cmd = parent.add_subcommand("detect", "detect AprilTags in images or a video and print them");
  cp::app::addCommonOptions(*cmd, opts->common, cp::app::kConfigOption);
  cmd->add_option("inputs", opts->inputs, "image files, video files, a camera index or an http(s) URL")->required();
  cmd->add_option("--family", opts->family, "tag family (default: the scene's tags.family, else tag36h11)");
  cmd->add_option("--decimate", opts->decimate, "quad decimation factor, 1..8");
  cmd->add_option("--blur", opts->blur, "Gaussian blur sigma before quad detection (px), -10..10 (negative sharpens)");
  cmd->add_flag("--no-refine-edges", opts->no_refine, "do not refine quad edges at full resolution");
  cmd->add_option("--threads", opts->threads, "detector threads, 1..64");
  cmd->add_flag("--json", opts->json, "one JSON object per frame (JSON lines)");
  cmd->add_option("--max-frames", opts->max_frames, "frames per input (0 = all; live inputs default to 30)");
  cmd->add_option("--timeout", opts->timeout, "seconds to wait for a frame from a live input (<= 3600)");
  return [opts]() { return runDetect(*opts); };
}};

}  // namespace
