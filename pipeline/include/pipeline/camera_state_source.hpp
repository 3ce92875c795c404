#pragma once
// A live camera (device, MJPEG/HTTP stream, or a video file played as one)
// and the robot's odometry as the push loop's state source: the loop runs
// on the monotonic clock and a stalled camera yields stale ticks (so the
// safety layer stops the robot, and the push resumes when frames return)
// until the stall outlasts `camera_lost_timeout`. (Replay of a recording:
// replay_state_source.hpp.)
#include <optional>
#include <utility>
#include <vector>

#include "perception/frame_source.hpp"
#include "pipeline/recorder.hpp"
#include "pipeline/tick_state.hpp"
#include "pipeline/vision_tracker.hpp"
#include "robot_io/driver.hpp"

namespace cp::pipeline {

struct CameraSourceParams {
  double camera_lost_timeout = 5.0;  ///< s without frames before the camera counts as lost (live only)
  /// s without frames after which a failing skill (the object lost, 2 s by
  /// default) is blamed on the camera: a runtime fault (live only). Longer
  /// than a stall the push rides through, shorter than the skill's timeout.
  double silence_is_fault = 1.0;
  double latency = 0.0;              ///< s, the scene's camera.latency: a frame was taken this long before its stamp
};

class CameraStateSource : public StateSource {
 public:
  /// Odometry from `driver` (may be null); `recorder` (may be null) records
  /// it and the frames (the first camera's as its camera 0).
  CameraStateSource(perception::FrameSource& frames, VisionTracker& tracker, robot_io::Driver* driver,
                  Recorder* recorder, const CameraSourceParams& params);
  /// With two cameras: `frames` is the overhead camera (it paces the loop);
  /// this one, the camera on the robot, is read without waiting each tick,
  /// fused as well, and recorded as the recorder's onboard camera.
  void setSecondCamera(perception::FrameSource* frames, double latency) {
    second_ = frames;
    second_latency_ = latency;
  }
  /// A further fixed camera (a wall camera, a second overhead one): the
  /// tracker's fixed camera `index`, read without waiting each tick like the
  /// second camera and fused; not recorded.
  void addFixedCamera(perception::FrameSource* frames, std::size_t index, double latency) {
    more_fixed_.push_back({frames, index, latency});
  }

  bool next(TickState& out) override;
  std::string endReason() const override { return reason_; }
  std::optional<std::string> inputFault() const override;
  std::optional<PerceptionCounts> perceptionCounts() const override {
    return tracker_.counts(frames_.droppedFrames());
  }

 private:
  perception::FrameSource& frames_;
  perception::FrameSource* second_ = nullptr;
  double second_latency_ = 0.0;
  struct FixedCamera {
    perception::FrameSource* frames;
    std::size_t index;
    double latency;
  };
  std::vector<FixedCamera> more_fixed_;
  VisionTracker& tracker_;
  robot_io::Driver* driver_ = nullptr;
  Recorder* recorder_ = nullptr;
  CameraSourceParams params_;
  double stall_start_ = -1.0;
  double now_ = 0.0;  ///< the last tick's time
  double last_odometry_stamp_ = -1e300;  ///< the newest odometry sample taken
  std::string reason_ = "input ended";
};

}  // namespace cp::pipeline
