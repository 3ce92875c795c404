#include "calib/live_views.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "calib/atomic_image.hpp"
#include "core/angles.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"

namespace cp::calib {

LiveClock LiveClock::monotonic() {
  return {[] { return monotonicNow(); },
          [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }};
}

void collectLiveViews(const LiveViewParams& o, perception::FrameSource& source, const OdometryPoll& odometry,
                      const std::string& robot, OnRobotCalibrator& calibrator, const std::filesystem::path& out,
                      std::vector<cv::Mat>& frames, const LiveClock& clock) {
  const Pose2& origin = o.odometry_origin;
  const double deadline = clock.now() + o.timeout;
  std::optional<Pose2> still;  // odometry pose while it does not change
  double still_since = 0.0;
  std::vector<Pose2> tried;  // world poses already used (or without an anchor)
  int odometry_failures = 0;
  spdlog::info("live: drive the robot to {} pose(s) with anchors in the camera's view and stop {:.1f} s at each",
               o.views, o.settle);
  while (static_cast<int>(calibrator.views().size()) < o.views) {
    if (clock.now() > deadline) {
      if (calibrator.views().empty())
        throw InputError("--timeout " + fmt::format("{:.0f}", o.timeout) + " s: no view with an anchor was taken");
      spdlog::warn("--timeout: {} of {} views taken; calibrating with those", calibrator.views().size(), o.views);
      break;
    }
    clock.sleep(0.05);
    std::string error;
    const auto pose = odometry(error);
    if (!pose) {
      if (++odometry_failures > 40) throw RuntimeFault(robot + ": no odometry: " + error);
      continue;
    }
    odometry_failures = 0;
    if (!still || std::hypot(pose->x - still->x, pose->y - still->y) > 0.001 ||
        std::abs(wrapAngle(pose->yaw - still->yaw)) > 0.001) {
      still = pose;
      still_since = clock.now();
      continue;
    }
    if (clock.now() - still_since < o.settle) continue;
    const Vec2 p = origin.position() + origin.rotateToWorld(pose->position());
    const Pose2 world{p.x(), p.y(), wrapAngle(origin.yaw + pose->yaw)};
    if (std::any_of(tried.begin(), tried.end(), [&](const Pose2& t) {
          return std::hypot(t.x - world.x, t.y - world.y) < 0.10 && std::abs(wrapAngle(t.yaw - world.yaw)) < 0.175;
        }))
      continue;
    tried.push_back(world);
    perception::Frame frame;
    bool fresh = false;
    for (int k = 0; k < 20 && !fresh; ++k) {  // the newest frame, taken after the robot stopped
      if (!source.read(frame)) throw RuntimeFault(source.describe() + ": no frame: " + source.lastError());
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
    writeImageAtomically(file, frame.image);
    frames.push_back(frame.image.clone());
    spdlog::info("view {} taken with the robot at ({:.3f}, {:.3f}, {:.4f}): {} anchor(s); {}", calibrator.views().size(),
                 world.x, world.y, world.yaw, calibrator.views().back().anchors.size(), file.string());
  }
}

}  // namespace cp::calib
