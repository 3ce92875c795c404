#pragma once
// The live views of `calibrate on-robot --camera --robot-url`: the operator
// drives the robot between poses (this never moves it); a view is taken once
// the robot's odometry has stood still for `settle` seconds at a pose 10 cm or
// 10 degrees away from every earlier one, from the camera's newest frame
// (exposed after the robot stopped), when it shows an anchor. The odometry
// and the clock come from the caller: a RobotinoClient and the monotonic
// clock in the command, fakes in a test.
#include <opencv2/core.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calib/on_robot_calibration.hpp"
#include "core/geometry.hpp"
#include "perception/frame_source.hpp"

namespace cp::calib {

struct LiveViewParams {
  int views = 3;          ///< views to take
  double settle = 1.0;    ///< s the odometry must stand still before a view
  double timeout = 600.0; ///< s for all views; then calibrate with those taken (none: InputError)
  Pose2 odometry_origin;  ///< the world pose of the odometry frame (where it was reset)
};

/// The robot's odometry pose (x, y, phi) now, or nullopt with `error` set.
using OdometryPoll = std::function<std::optional<Pose2>(std::string& error)>;

/// Seconds on the clock the frames are stamped with, and a wait on it.
struct LiveClock {
  std::function<double()> now;
  std::function<void(double seconds)> sleep;
  static LiveClock monotonic();
};

/// Polls the odometry every 50 ms and adds each view to `calibrator`, its
/// frame saved as out/view_N.png and appended to `frames`. `robot` names the
/// odometry in messages ("--robot-url URL"). More than 40 failed polls in a
/// row are a RuntimeFault, as is a camera without a frame; a frame without an
/// anchor is skipped with a warning (drive on to another pose).
void collectLiveViews(const LiveViewParams& params, perception::FrameSource& camera, const OdometryPoll& odometry,
                      const std::string& robot, OnRobotCalibrator& calibrator, const std::filesystem::path& out,
                      std::vector<cv::Mat>& frames, const LiveClock& clock = LiveClock::monotonic());

}  // namespace cp::calib
