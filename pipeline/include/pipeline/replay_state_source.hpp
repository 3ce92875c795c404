#pragma once
// A recording (recording.hpp) as the push loop's state source: the frames of
// each recorded camera and the recorded odometry fed to the tracker in stamp
// order, on the recording's own clock. A tick happens at each sample of the
// stream that paced the recorded loop (the odometry of a lockstep
// simulation, the first camera's frames of a live run); it takes every
// odometry sample, then every frame, stamped up to its time (at one stamp:
// the odometry first, then the cameras in the recording's order, as the
// loop fed them), so a simulated push replays to the very estimates it had.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "perception/frame_source.hpp"
#include "pipeline/recorder.hpp"
#include "pipeline/recording.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tick_state.hpp"
#include "pipeline/vision_tracker.hpp"

namespace cp::pipeline {

struct ReplayCamera {
  std::unique_ptr<perception::FrameSource> frames;  ///< the video, stamped by its sidecar
  bool onboard = false;  ///< fed as the camera on the robot (else as the overhead one)
  double latency = 0.0;  ///< s subtracted from each stamp
};

/// What `replay` feeds: the recorded cameras, opened, and the odometry.
struct RecordingInput {
  std::vector<ReplayCamera> cameras;
  std::vector<std::pair<double, std::array<double, 7>>> odometry;
  RecordingClock clock = RecordingClock::Camera;
  std::filesystem::path dir;            ///< where the recording lies (background.png, odometry.csv)
  std::filesystem::path odometry_file;  ///< empty: none
  std::string describe;                 ///< for the log: "camera.mkv (overhead), camera_onboard.mkv (onboard)"
};

/// `video`: a recording's directory, or one of its videos (either way every
/// camera its recording.yaml lists), or any video (the scene's first camera,
/// paced by its frames, as a recording without recording.yaml). Each listed
/// camera is matched to the scene's camera of its mount (one the scene lacks
/// is left out, with a warning). `odometry`: empty for the recording's own.
/// InputError naming the file when a listed video or its timestamps, or the
/// odometry a lockstep recording is paced by, is missing.
RecordingInput openRecording(const Scene& scene, const std::filesystem::path& video,
                             const std::filesystem::path& odometry);

class ReplayStateSource : public StateSource {
 public:
  /// `cameras`: the first paces the replay under RecordingClock::Camera.
  ReplayStateSource(std::vector<ReplayCamera> cameras, VisionTracker& tracker,
                    std::vector<std::pair<double, std::array<double, 7>>> odometry, RecordingClock clock);

  bool next(TickState& out) override;
  std::string endReason() const override { return reason_; }
  bool endIsNormal() const override { return true; }
  std::optional<PerceptionCounts> perceptionCounts() const override;

 private:
  struct Stream {
    ReplayCamera camera;
    std::optional<perception::Frame> pending;  ///< the next frame, read ahead
    cv::Mat last;                              ///< the last frame fed
    bool ended = false;                        ///< the video has no more frames
  };
  /// The stamp of the next tick, or nullopt at the end of the clock's stream.
  std::optional<double> nextTick();
  void peek(Stream& s);

  std::vector<Stream> streams_;
  VisionTracker& tracker_;
  std::vector<std::pair<double, std::array<double, 7>>> odometry_;
  RecordingClock clock_;
  std::size_t next_odometry_ = 0;
  std::string reason_ = "end of the recording";
};

}  // namespace cp::pipeline
