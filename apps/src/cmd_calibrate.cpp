// `corridor_push calibrate intrinsics|floor|on-robot` (docs/cli.md): wires frame
// sources, the live display and the output files to calib/. The calibration
// logic itself lives in the calib library.
#include <glob.h>
#include <spdlog/spdlog.h>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>

#include "calib/atomic_image.hpp"
#include "calib/floor_calibration.hpp"
#include "calib/intrinsics.hpp"
#include "calib/on_robot_calibration.hpp"
#include "calib/view_collector.hpp"
#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/angles.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "perception/frame_source.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/robotino_client.hpp"

namespace {

using cp::InputError;

/// Where frames come from: image files, a video file / URL, or a camera.
struct SourceOptions {
  std::vector<std::string> images;  // files or glob patterns
  std::string video;
  int camera = -1;
  int every = 1;          // video: use every Nth frame
  int max_frames = 3000;  // video / camera: stop after this many frames
};

std::vector<std::string> expandGlobs(const std::vector<std::string>& patterns) {
  std::vector<std::string> files;
  for (const auto& pattern : patterns) {
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
    if (rc == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (rc != 0) throw InputError("--images: no file matches '" + pattern + "'");
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

cv::VideoCapture openCapture(const SourceOptions& s) {
  cv::VideoCapture cap;
  if (s.camera >= 0) {
    cap.open(s.camera);
    if (!cap.isOpened()) throw InputError("--camera " + std::to_string(s.camera) + ": cannot open the camera");
  } else {
    cap.open(s.video);
    if (!cap.isOpened()) throw InputError("--video: cannot open '" + s.video + "'");
  }
  return cap;
}

std::string describeSource(const SourceOptions& s) {
  if (!s.images.empty()) return "--images";
  if (s.camera >= 0) return "camera " + std::to_string(s.camera);
  return "'" + s.video + "'";
}

void requireOneSource(const SourceOptions& s, const std::string& images_option) {
  const int n = (s.images.empty() ? 0 : 1) + (s.video.empty() ? 0 : 1) + (s.camera >= 0 ? 1 : 0);
  if (n != 1) throw InputError("give exactly one frame source: " + images_option + ", --video or --camera");
  if (s.every < 1) throw InputError("--every: must be >= 1");
}

/// Feeds every frame of the source to `take`; `take` returns false to stop.
/// A live window shows `draw(frame)` unless headless; q or Esc stops.
template <typename Take, typename Draw>
void forEachFrame(const SourceOptions& s, bool headless, const std::string& window, Take take, Draw draw) {
  if (!s.images.empty()) {
    for (const auto& f : expandGlobs(s.images)) {
      const cv::Mat img = cv::imread(f, cv::IMREAD_COLOR);
      if (img.empty()) {
        spdlog::warn("{}: not a readable image, skipped", f);
        continue;
      }
      if (!take(img, f)) break;
    }
    return;
  }
  cv::VideoCapture cap = openCapture(s);
  const bool live = s.camera >= 0;
  const bool show = live && !headless;
  cv::Mat frame;
  for (int i = 0; i < s.max_frames; ++i) {
    if (!cap.read(frame) || frame.empty()) {
      if (live) throw cp::RuntimeFault("camera " + std::to_string(s.camera) + " stopped delivering frames");
      break;
    }
    if (!live && i % s.every != 0) continue;
    const bool more = take(frame, (live ? "camera frame " : "frame ") + std::to_string(i));
    if (show) {
      cv::imshow(window, draw(frame));
      const int key = cv::waitKey(1);
      if (key == 'q' || key == 27) break;
    }
    if (!more) break;
  }
  if (show) cv::destroyWindow(window);
}

// ---------------------------------------------------------------- intrinsics

struct IntrinsicsOptions {
  cp::app::CommonOptions common;
  SourceOptions source;
  std::string board = "9x6";
  std::string board_type = "chessboard";
  double square = 0.025;
  double marker = 0.0;
  std::string dictionary = "DICT_5X5_100";
  std::string name = "camera";
  int views = 25;  // video / camera: stop once this many informative views are taken
  cp::calib::IntrinsicsParams params;
};

int runIntrinsics(const IntrinsicsOptions& o) {
  requireOneSource(o.source, "--images");
  cp::calib::BoardSpec spec;
  spec.type = cp::calib::parseBoardType(o.board_type);
  cp::calib::parseBoardSize(o.board, spec);
  spec.square = cp::requirePositive(o.square, "--square");
  spec.marker = o.marker;
  spec.dictionary = o.dictionary;
  const auto out = cp::app::prepareOutput(o.common, "calibrate-intrinsics");
  const cp::calib::BoardDetector detector(spec);
  cp::calib::ViewCollectorParams cp_params;
  cp_params.select_informative = o.source.images.empty();  // the operator chose each image
  cp_params.coverage = o.params.coverage;
  cp::calib::ViewCollector collector(detector, cp_params);
  cp::calib::ViewCollector::Feed last;
  spdlog::info("looking for a {}", spec.describe());
  forEachFrame(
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
  collector.requireBoardSeen(describeSource(o.source));
  const auto result = cp::calib::calibrateIntrinsics(collector.views(), collector.imageSize(), o.params, o.name);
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
  cp::saveCameraIntrinsics(result.camera, file);
  spdlog::info("wrote {}", file.string());
  return cp::kExitOk;
}

// --------------------------------------------------------------------- floor

struct FloorOptions {
  cp::app::CommonOptions common;
  SourceOptions source;
  std::string intrinsics;
  cp::calib::FloorCalibParams params;
};

int runFloor(FloorOptions o) {
  if (o.common.config.empty()) throw InputError("--config: the scene file (with its tags.anchors) is required");
  (void)cp::pipeline::loadScene(o.common.config, cp::pipeline::SceneUse::Tool);  // every key, as `sim` checks them
  const auto scene = cp::YamlReader::fromFile(o.common.config);
  const auto layout = cp::perception::loadTagLayout(scene.child("tags"));
  // The camera over the floor: `camera:`, or the overhead one of `cameras:`.
  const cp::YamlReader camera = cp::pipeline::sceneCameraEntry(scene, "overhead");
  std::filesystem::path intrinsics_file = o.intrinsics;
  if (intrinsics_file.empty()) intrinsics_file = camera.getPath("intrinsics");
  const auto intrinsics = cp::loadCameraIntrinsics(intrinsics_file);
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
  requireOneSource(o.source, "--image");
  cp::calib::FloorCalibrator calibrator(layout, intrinsics, o.params);
  const auto out = cp::app::prepareOutput(o.common, "calibrate-floor");
  cv::Mat last_frame;
  forEachFrame(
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
  cp::calib::writeImageAtomically(check, calibrator.drawResult(last_frame, result));
  spdlog::info("wrote {}", check.string());
  if (!result.acceptable()) throw InputError("floor calibration refused, floor.yaml not written: " + result.refusal);
  const auto file = out / "floor.yaml";
  cp::perception::saveFloorCalibration(result.calibration, file);
  spdlog::info("wrote {}", file.string());
  return cp::kExitOk;
}

// ------------------------------------------------------------------ on-robot

struct OnRobotOptions {
  cp::app::CommonOptions common;
  std::string intrinsics;
  std::vector<std::string> views;  // IMAGE:x,y,yaw
  // Live: frames from a camera, robot poses from the robot's odometry.
  std::string camera;
  std::string robot_url;
  std::string odometry_origin = "0,0,0";  // x,y,yaw: the world pose of the odometry frame
  int live_views = 3;
  double settle = 1.0;    // s the odometry must stand still before a view is taken
  double timeout = 600.0; // s for all live views
  cp::calib::OnRobotParams params;
};

/// One number of a --view pose; an angle may end in "deg".
double parseViewNumber(const std::string& text, bool angle, const std::string& spec) {
  std::string t = text;
  double scale = 1.0;
  if (angle && t.size() > 3 && t.compare(t.size() - 3, 3, "deg") == 0) {
    t.resize(t.size() - 3);
    scale = M_PI / 180.0;
  }
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
    throw InputError("--view '" + spec + "': '" + text + "' is not a number");
  return v * scale;
}

/// x,y,yaw (metres, radians or NNdeg); nullopt when not three fields.
std::optional<cp::Pose2> parsePose(const std::string& text, const std::string& spec) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3) return std::nullopt;
  return cp::Pose2{parseViewNumber(parts[0], false, spec), parseViewNumber(parts[1], false, spec),
                   parseViewNumber(parts[2], true, spec)};
}

/// IMAGE:x,y,yaw, split at the last ':' so the image path may hold colons.
std::pair<std::string, cp::Pose2> parseView(const std::string& spec) {
  const auto colon = spec.rfind(':');
  const auto usage = [&]() {
    return InputError("--view '" + spec + "': expected IMAGE:x,y,yaw, the robot's pose in the world when the image "
                      "was taken (metres, radians or e.g. 90deg), e.g. shot1.png:1.0,0.5,0.0");
  };
  if (colon == std::string::npos || colon == 0) throw usage();
  const auto pose = parsePose(spec.substr(colon + 1), spec);
  if (!pose) throw usage();
  return {spec.substr(0, colon), *pose};
}

/// Live views: a view is taken once the robot's odometry has stood still for
/// `settle` seconds at a pose 10 cm or 10 degrees away from every earlier
/// view, and the camera's newest frame (arrived after the robot stopped)
/// shows an anchor. The operator drives the robot between poses; this
/// command never moves it. Each frame is saved as view_N.png in `out`.
void collectLiveViews(const OnRobotOptions& o, const cp::CameraIntrinsics& intrinsics,
                      cp::calib::OnRobotCalibrator& calibrator, const std::filesystem::path& out,
                      std::vector<cv::Mat>& frames) {
  const auto origin = parsePose(o.odometry_origin, "--odometry-origin");
  if (!origin) throw InputError("--odometry-origin '" + o.odometry_origin + "': expected x,y,yaw (m, rad or NNdeg)");
  if (o.live_views < 1) throw InputError("--views: must be >= 1");
  if (!(o.settle >= 0.1 && o.settle <= 60.0)) throw InputError("--settle: must be in 0.1..60 s");
  if (!(o.timeout > 0.0)) throw InputError("--timeout: must be > 0 s");
  cp::perception::FrameSourceOptions fo;
  fo.limits = cp::perception::FrameLimits{}.withCamera(intrinsics);
  const auto source = cp::perception::openFrameSource(o.camera, fo);
  cp::robot_io::RobotinoClient robot(cp::robot_io::parseRobotinoUrl(o.robot_url), cp::robot_io::ClientParams{});
  const double deadline = cp::monotonicNow() + o.timeout;
  std::optional<cp::Pose2> still;  // odometry pose while it does not change
  double still_since = 0.0;
  std::vector<cp::Pose2> tried;  // world poses already used (or without an anchor)
  int odometry_failures = 0;
  spdlog::info("live: drive the robot to {} pose(s) with anchors in the camera's view and stop {:.1f} s at each",
               o.live_views, o.settle);
  while (static_cast<int>(calibrator.views().size()) < o.live_views) {
    if (cp::monotonicNow() > deadline) {
      if (calibrator.views().empty())
        throw InputError("--timeout " + fmt::format("{:.0f}", o.timeout) + " s: no view with an anchor was taken");
      spdlog::warn("--timeout: {} of {} views taken; calibrating with those", calibrator.views().size(), o.live_views);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::string error;
    const auto odom = robot.getOdometry(error);
    if (!odom) {
      if (++odometry_failures > 40)
        throw cp::RuntimeFault("--robot-url " + o.robot_url + ": no odometry: " + error);
      continue;
    }
    odometry_failures = 0;
    const cp::Pose2 pose{odom->x, odom->y, odom->phi};
    if (!still || std::hypot(pose.x - still->x, pose.y - still->y) > 0.001 ||
        std::abs(cp::wrapAngle(pose.yaw - still->yaw)) > 0.001) {
      still = pose;
      still_since = cp::monotonicNow();
      continue;
    }
    if (cp::monotonicNow() - still_since < o.settle) continue;
    const cp::Vec2 p = origin->position() + origin->rotateToWorld(pose.position());
    const cp::Pose2 world{p.x(), p.y(), cp::wrapAngle(origin->yaw + pose.yaw)};
    if (std::any_of(tried.begin(), tried.end(), [&](const cp::Pose2& t) {
          return std::hypot(t.x - world.x, t.y - world.y) < 0.10 && std::abs(cp::wrapAngle(t.yaw - world.yaw)) < 0.175;
        }))
      continue;
    tried.push_back(world);
    cp::perception::Frame frame;
    bool fresh = false;
    for (int k = 0; k < 20 && !fresh; ++k) {  // the newest frame, taken after the robot stopped
      if (!source->read(frame))
        throw cp::RuntimeFault(source->describe() + ": no frame: " + source->lastError());
      fresh = frame.stamp >= still_since + o.settle;
    }
    const auto file = out / ("view_" + std::to_string(calibrator.views().size()) + ".png");
    try {
      calibrator.addView(frame.image, world, file.string());
    } catch (const InputError& e) {
      spdlog::warn("robot at ({:.3f}, {:.3f}, {:.3f}): {}; move on to another pose", world.x, world.y, world.yaw,
                   e.what());
      continue;
    }
    cp::calib::writeImageAtomically(file, frame.image);
    frames.push_back(frame.image.clone());
    spdlog::info("view {} taken with the robot at ({:.3f}, {:.3f}, {:.4f}): {} anchor(s); {}", calibrator.views().size(),
                 world.x, world.y, world.yaw, calibrator.views().back().anchors.size(), file.string());
  }
}

int runOnRobot(const OnRobotOptions& o) {
  if (o.common.config.empty()) throw InputError("--config: the scene file (with its tags.anchors) is required");
  const bool live = !o.camera.empty() || !o.robot_url.empty();
  if (live && (o.camera.empty() || o.robot_url.empty()))
    throw InputError("--camera and --robot-url go together: frames from the camera, robot poses from its odometry");
  if (live && !o.views.empty()) throw InputError("give either --view images or --camera with --robot-url, not both");
  if (!live && o.views.empty())
    throw InputError("--view IMAGE:x,y,yaw: give at least one image and the robot's pose when it was taken "
                     "(2 or more poses check each other), or --camera and --robot-url");
  (void)cp::pipeline::loadScene(o.common.config, cp::pipeline::SceneUse::Tool);  // every key, as `sim` checks them
  const auto scene = cp::YamlReader::fromFile(o.common.config);
  const auto layout = cp::perception::loadTagLayout(scene.child("tags"));
  std::filesystem::path intrinsics_file = o.intrinsics;
  if (intrinsics_file.empty()) {
    // The camera on the robot: `camera:`, or the onboard one of `cameras:`.
    if (!scene.has("camera") && !scene.has("cameras"))
      throw InputError(scene.where("camera.intrinsics") + ": missing; pass --intrinsics camera.yaml");
    const cp::YamlReader camera = cp::pipeline::sceneCameraEntry(scene, "onboard");
    if (!camera.has("intrinsics"))
      throw InputError(camera.where("intrinsics") + ": missing; pass --intrinsics camera.yaml");
    intrinsics_file = camera.getPath("intrinsics");
  }
  const auto intrinsics = cp::loadCameraIntrinsics(intrinsics_file);
  std::vector<std::pair<std::string, cp::Pose2>> views;
  for (const auto& spec : o.views) views.push_back(parseView(spec));  // all parsed before any image is read
  cp::calib::OnRobotCalibrator calibrator(layout, intrinsics, o.params);
  const auto out = cp::app::prepareOutput(o.common, "calibrate-on-robot");
  std::vector<cv::Mat> frames;
  if (live) collectLiveViews(o, intrinsics, calibrator, out, frames);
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
    cp::calib::writeImageAtomically(check, calibrator.drawResult(frames[i], i, result));
    spdlog::info("wrote {}", check.string());
  }
  if (!result.acceptable())
    throw InputError("on-robot calibration refused, on_robot.yaml not written: " + result.refusal);
  const auto file = out / "on_robot.yaml";
  cp::calib::saveOnRobotCalibration(result, intrinsics_file.string(), file);
  spdlog::info("wrote {}; paste the line below under the scene's camera:", file.string());
  std::printf("%s\n", cp::calib::onRobotSceneLine(p).c_str());
  std::fflush(stdout);
  return cp::kExitOk;
}

void addSourceOptions(CLI::App& cmd, SourceOptions& s, bool many_images) {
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

  auto io = std::make_shared<IntrinsicsOptions>();
  auto* in = cal->add_subcommand("intrinsics", "camera intrinsics from chessboard or ChArUco views; writes camera.yaml");
  cp::app::addCommonOptions(*in, io->common, cp::app::kOutOption | cp::app::kHeadlessOption);
  addSourceOptions(*in, io->source, true);
  in->add_option("--board", io->board, "inner corners COLSxROWS (squares minus one), default 9x6");
  in->add_option("--board-type", io->board_type, "chessboard | charuco");
  in->add_option("--square", io->square, "square edge, metres");
  in->add_option("--marker", io->marker, "ChArUco marker edge, metres (default 0.75 x square)");
  in->add_option("--dictionary", io->dictionary, "ChArUco ArUco dictionary");
  in->add_option("--name", io->name, "camera_name written to camera.yaml");
  in->add_option("--views", io->views, "video / camera: stop after this many informative views");
  in->add_option("--min-views", io->params.min_views, "refuse with fewer usable views");
  in->add_option("--max-rms", io->params.max_rms_px, "refuse above this RMS reprojection error, px");
  in->add_flag("--k3", io->params.estimate_k3, "also estimate k3 (wide-angle lenses)");

  auto fo = std::make_shared<FloorOptions>();
  auto* fl = cal->add_subcommand("floor", "the camera's pose over the floor from the scene's anchor tags; writes floor.yaml");
  cp::app::addCommonOptions(*fl, fo->common);
  addSourceOptions(*fl, fo->source, false);
  fl->add_option("--intrinsics", fo->intrinsics, "camera_info YAML (default: the scene's camera.intrinsics)");
  fl->add_option("--frames", fo->params.max_frames, "frames with anchors to average");
  fl->add_option("--max-error", fo->params.max_reprojection_px, "refuse above this RMS reprojection error, px");
  fl->add_option("--max-anchor-error", fo->params.max_anchor_error_px,
                 "refuse when one anchor reprojects worse than this, px");

  auto ro = std::make_shared<OnRobotOptions>();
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
                 "live: x,y,yaw, the world pose of the odometry frame (where it was reset; default 0,0,0)");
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
    if (in->parsed()) return runIntrinsics(*io);
    if (fl->parsed()) return runFloor(*fo);
    if (rb->parsed()) return runOnRobot(*ro);
    return cp::kExitBadInput;
  };
}};

}  // namespace
