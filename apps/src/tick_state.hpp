#pragma once
// What the push loop knows at one tick, from whichever source: the fused
// estimates with their ages, the camera frame if there is one, and the
// ground truth when the world is simulated.
#include <opencv2/core.hpp>

#include <optional>

#include "core/geometry.hpp"

namespace cp::app {

struct TickState {
  double t = 0.0;                 ///< s, the loop's clock (simulated or monotonic)
  bool robot_ok = false;
  Pose2 robot;
  double robot_age = 1e9;         ///< s since the robot was last measured
  bool object_ok = false;
  Vec2 object = Vec2::Zero();     ///< bounding-circle centre
  double object_radius = 0.0;     ///< estimated (or configured) bounding radius
  double object_age = 1e9;
  cv::Mat frame;                  ///< camera image of this tick (may be empty)
  std::optional<Pose2> true_robot;   ///< simulation only
  std::optional<Vec2> true_object;   ///< simulation only
};

/// Where the loop's state comes from. next() advances one tick: the
/// simulator steps its world (applying the last command), a live source
/// waits for the next frame, a replay reads the next recorded frame.
class StateSource {
 public:
  virtual ~StateSource() = default;
  /// False when the input has ended (end of a video) or failed for good.
  virtual bool next(TickState& out) = 0;
  /// Why next() returned false.
  virtual std::string endReason() const { return "input ended"; }
};

}  // namespace cp::app
