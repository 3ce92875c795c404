#pragma once
// Records what a push saw, so any run can be replayed and inspected later:
// the raw camera frames (lossless FFV1 video, MJPG where FFV1 is missing)
// with one timestamp per frame in a sidecar, and the wheel odometry.
#include <opencv2/core.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/video_file.hpp"

namespace cp::pipeline {

/// compressed: H.264 (x264, CRF 14) in camera.mkv, about 1.4 MB/s for rendered 720p at 15 fps,
/// replayed estimates within about a millimetre of the live ones
/// (tests/apps); MJPEG in camera.avi where no H.264 encoder exists.
/// lossless: FFV1 in camera.mkv, about 36 MB/s at 720p.
enum class RecordCodec { Compressed, Lossless };

/// "compressed" | "lossless"; InputError naming `option` otherwise.
RecordCodec parseRecordCodec(const std::string& text, const std::string& option);

/// Refuses (InputError) to record into `dir` when an hour of recording at
/// `fps` with `codec` would not fit on its disk.
void checkRecordingSpace(const std::filesystem::path& dir, RecordCodec codec, double fps);

class Recorder {
 public:
  /// Writes <dir>/camera.mkv (+ camera.mkv.timestamps) and <dir>/odometry.csv.
  /// `when_behind`: Drop for a live loop (never lose time), Wait for a
  /// lockstep simulation (never lose a frame).
  Recorder(std::filesystem::path dir, double fps, WhenBehind when_behind, RecordCodec codec = RecordCodec::Compressed);
  /// A failed write (a full disk) stops the recording, never the push: the
  /// error is logged once, naming the file, and later calls do nothing.
  void recordFrame(const cv::Mat& frame, double stamp);
  void recordOdometry(double stamp, const std::array<double, 7>& odometry);
  bool recording() const { return recording_; }

 private:
  std::filesystem::path odometry_file_;
  std::ofstream odometry_;
  bool recording_ = true;
  VideoFile video_;  ///< encodes on its own thread
};

/// Reads odometry.csv as written by Recorder: (stamp, [x, y, phi, vx, vy, omega, seq]).
std::vector<std::pair<double, std::array<double, 7>>> loadOdometryCsv(const std::filesystem::path& file);

}  // namespace cp::pipeline
