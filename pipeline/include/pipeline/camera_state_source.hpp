#pragma once
// A camera (device, MJPEG/HTTP stream, or a recorded video for replay) and
// the robot's odometry as the push loop's state source. Live: the loop runs
// on the monotonic clock and a stalled camera yields stale ticks (so the
// safety layer stops the robot, and the push resumes when frames return)
// until the stall outlasts `camera_lost_timeout`. Replay: the clock is the
// recording's own timestamps, odometry comes from the recorded file.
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
  /// Live: odometry from `driver` (may be null), recorded by `recorder` (may be null).
  CameraStateSource(perception::FrameSource& frames, VisionTracker& tracker, robot_io::Driver* driver,
                  Recorder* recorder, const CameraSourceParams& params);
  /// Replay: the recording's clock, and its odometry samples (may be empty).
  CameraStateSource(perception::FrameSource& frames, VisionTracker& tracker,
                  std::vector<std::pair<double, std::array<double, 7>>> odometry, double latency = 0.0);
  /// Live with two cameras: `frames` is the overhead camera (it paces the
  /// loop and is the one recorded); this one, the camera on the robot, is
  /// read without waiting each tick and fused as well.
  void setSecondCamera(perception::FrameSource* frames, double latency) {
    second_ = frames;
    second_latency_ = latency;
  }

  bool next(TickState& out) override;
  std::string endReason() const override { return reason_; }
  bool endIsNormal() const override { return replay_; }
  std::optional<std::string> inputFault() const override;
  std::optional<PerceptionCounts> perceptionCounts() const override {
    return tracker_.counts(frames_.droppedFrames());
  }

 private:
  perception::FrameSource& frames_;
  perception::FrameSource* second_ = nullptr;
  double second_latency_ = 0.0;
  VisionTracker& tracker_;
  robot_io::Driver* driver_ = nullptr;
  Recorder* recorder_ = nullptr;
  CameraSourceParams params_;
  bool replay_ = false;
  std::vector<std::pair<double, std::array<double, 7>>> odometry_;
  std::size_t next_odometry_ = 0;
  double stall_start_ = -1.0;
  double last_t_ = 0.0;
  double now_ = 0.0;  ///< the last tick's time
  std::string reason_ = "input ended";
};

}  // namespace cp::pipeline
