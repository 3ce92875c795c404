#pragma once
// What the push loop knows at one tick, from whichever source: the fused
// estimates with their ages, the camera frame if there is one, the time the
// perception stages took, and the ground truth when the world is simulated.
#include <opencv2/core.hpp>

#include <algorithm>
#include <optional>
#include <string>

#include "core/geometry.hpp"
#include "core/moving_obstacles.hpp"
#include "core/telemetry.hpp"

namespace cp::pipeline {

/// Milliseconds per stage of one tick (NaN when the stage did not run), the
/// columns t_detect_ms .. t_send_ms of telemetry.csv.
struct StageTimes {
  double detect_ms = kNaN;    ///< tag detection on the frame
  double estimate_ms = kNaN;  ///< poses, footprint, state estimator
  double skill_ms = kNaN;     ///< target point + controller
  double send_ms = kNaN;      ///< safety layer + driver hand-off
};

struct TickState {
  /// The object's age as the skill and the safety layer judge staleness:
  /// within the absence allowance, as fresh as the robot's pose that
  /// carries its prediction; beyond it, its fix age.
  double judgedObjectAge() const {
    return object_age <= object_absence_allowance ? std::min(object_age, robot_age) : object_age;
  }

  double t = 0.0;                 ///< s, the loop's clock (simulated or monotonic)
  bool robot_ok = false;
  Pose2 robot;
  double robot_age = 1e9;         ///< s since the robot was last measured
  bool object_ok = false;
  Vec2 object = Vec2::Zero();     ///< bounding-circle centre
  double object_radius = 0.0;     ///< estimated (or configured) bounding radius
  double object_age = 1e9;        ///< s since the object's last fix
  double object_yaw = kNaN;       ///< rad, the object's yaw where the source measures it (NaN: it does not)
  /// s since the yaw was measured (vision: the object tag's last fix; the
  /// yaw is held, not predicted, in between)
  double object_yaw_age = 1e9;
  /// s: an object fix this old still counts as current (its estimate is
  /// predicted from the last fix and the contact): a camera on the robot
  /// loses the object while the robot relocates around it, the overhead
  /// camera a low object the robot's body hides (only while it does). 0: none.
  double object_absence_allowance = 0.0;
  /// People and other untagged movers, and the robot's distance sensors
  /// (empty where the source has none).
  MoverPicture movers;
  cv::Mat frame;                  ///< camera image of this tick (may be empty)
  StageTimes times;
  std::optional<Pose2> true_robot;   ///< simulation only
  std::optional<Vec2> true_object;   ///< simulation only
  std::optional<double> true_object_yaw;  ///< simulation only: rad, the pushed object's yaw
  std::vector<MovingObstacle> true_movers;  ///< simulation only: the movers as they are, stamped now
};

/// What perception did over a push (summary.json "perception"): the frames
/// it detected on, the frames the frame check refused (the source's and the
/// tracker's), and the detections the screen refused, by check
/// (perception/detection_screen.hpp).
struct PerceptionCounts {
  long frames = 0, frames_dropped = 0, detections_accepted = 0;
  long low_margin = 0, hamming = 0, unknown_id = 0, wrong_size = 0, wrong_height = 0;
  long detectionsRejected() const { return low_margin + hamming + unknown_id + wrong_size + wrong_height; }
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
  /// True when next() returning false is the normal end (a replay's last frame).
  virtual bool endIsNormal() const { return false; }
  /// Asked when the skill fails (the object lost, no progress): the input's
  /// own fault that explains it, if there is one now (a live camera that has
  /// sent nothing for a while). The session then ends with that fault (a
  /// runtime fault, exit 3) instead of the skill's reason.
  virtual std::optional<std::string> inputFault() const { return std::nullopt; }
  /// Perception's counts so far; nullopt where no camera is in the loop.
  virtual std::optional<PerceptionCounts> perceptionCounts() const { return std::nullopt; }
  /// The judge's last look: a simulated world runs `seconds` more with the
  /// robot stopped (an object still sliding counts where it comes to rest),
  /// then `out` holds the ground truth. False where there is no world to run.
  virtual bool settle(double seconds, TickState& out) {
    (void)seconds;
    (void)out;
    return false;
  }
};

}  // namespace cp::pipeline
