#pragma once
// Records what a push saw, so any run can be replayed and inspected later:
// the raw frames of each camera (H.264 or lossless FFV1) with one timestamp
// per frame in a sidecar, the wheel odometry, and recording.yaml saying
// which file is which camera (the layout: recording.hpp).
#include <opencv2/core.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/recording.hpp"
#include "pipeline/video_file.hpp"

namespace cp::pipeline {

/// compressed: H.264 (x264, CRF 14, 4:4:4) in camera.mkv (per camera: recording.hpp), about 0.5 MB/s for rendered 720p
/// at 15 fps, replayed estimates within about a millimetre of the live ones
/// (tests/apps); MJPEG in camera.avi where no H.264 encoder exists.
/// lossless: FFV1 in camera.mkv, about 36 MB/s at 720p.
enum class RecordCodec { Compressed, Lossless };

/// "compressed" | "lossless"; InputError naming `option` otherwise.
RecordCodec parseRecordCodec(const std::string& text, const std::string& option);

/// Refuses (InputError) to record into `dir` when `seconds` of recording
/// every camera of `layout` (its size and frame rate) with `codec` would not
/// fit on its disk.
void checkRecordingSpace(const std::filesystem::path& dir, RecordCodec codec, const RecordingLayout& layout,
                         double seconds = 3600.0);

class Recorder {
 public:
  /// Writes, for each camera of `layout`, <dir>/<recordedVideoStem>.mkv (+ its
  /// .timestamps sidecar), and <dir>/odometry.csv and <dir>/recording.yaml
  /// (recording.hpp). `when_behind`: Drop for a live loop (never lose time),
  /// Wait for a lockstep simulation (never lose a frame).
  Recorder(std::filesystem::path dir, RecordingLayout layout, WhenBehind when_behind,
           RecordCodec codec = RecordCodec::Compressed);
  /// Closes the videos and writes recording.yaml again with the files the
  /// encoders chose (camera.avi where no .mkv encoder exists); a camera that
  /// delivered no frame is left out of it.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Index of the camera of this mount in the layout, or -1.
  int cameraIndex(const std::string& mount) const;
  /// A failed write (a full disk) stops the recording, never the push: the
  /// error is logged once, naming the file, and later calls do nothing.
  void recordFrame(std::size_t camera, const cv::Mat& frame, double stamp);
  void recordOdometry(double stamp, const std::array<double, 7>& odometry);
  bool recording() const { return recording_; }

 private:
  std::filesystem::path dir_;
  RecordingLayout layout_;
  std::filesystem::path odometry_file_;
  std::ofstream odometry_;
  bool recording_ = true;
  double last_odometry_stamp_ = -1e300;  ///< on the recorded clock: each stamp once, in order
  std::vector<std::unique_ptr<VideoFile>> videos_;  ///< one per camera, each encoding on its own thread
};

/// odometry.csv's first line.
inline constexpr const char* kOdometryHeader = "t,x,y,phi,vx,vy,omega,seq";

/// Reads odometry.csv as written by Recorder: (stamp, [x, y, phi, vx, vy, omega, seq]).
/// InputError naming the file and line unless the first line is the header
/// and every other (non-blank) line is 8 finite numbers, seq a whole number
/// >= 0, each t later than the one before; and there is at least one sample.
std::vector<std::pair<double, std::array<double, 7>>> loadOdometryCsv(const std::filesystem::path& file);

/// True when `file` is the header alone (blank lines aside): what the
/// Recorder leaves when the robot sent no odometry (robot.driver: none).
bool odometryCsvHasNoSample(const std::filesystem::path& file);

}  // namespace cp::pipeline
