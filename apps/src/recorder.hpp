#pragma once
// Records what a push saw, so any run can be replayed and inspected later:
// the raw camera frames (lossless FFV1 video, MJPG where FFV1 is missing)
// with one timestamp per frame in a sidecar, and the wheel odometry.
#include <opencv2/videoio.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <optional>
#include <utility>
#include <vector>

namespace cp::app {

class Recorder {
 public:
  /// Writes <dir>/camera.mkv (+ camera.mkv.timestamps) and <dir>/odometry.csv.
  explicit Recorder(std::filesystem::path dir, double fps = 30.0);
  void recordFrame(const cv::Mat& frame, double stamp);
  void recordOdometry(double stamp, const std::array<double, 7>& odometry);
  std::filesystem::path videoPath() const { return video_path_; }

 private:
  std::filesystem::path dir_, video_path_;
  double fps_;
  cv::VideoWriter video_;
  std::ofstream stamps_, odometry_;
  bool video_failed_ = false;
  long long frame_count_ = 0;
};

/// Reads odometry.csv as written by Recorder: (stamp, [x, y, phi, vx, vy, omega, seq]).
std::vector<std::pair<double, std::array<double, 7>>> loadOdometryCsv(const std::filesystem::path& file);

}  // namespace cp::app
