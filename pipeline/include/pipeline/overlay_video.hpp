#pragma once
// Observers that show the camera with the overlay: overlay.mp4 (encoded on
// its own thread, with a legend of the overlay's marks) and the live OpenCV
// window (q or ESC asks for a stop).
#include <atomic>
#include <filesystem>

#include "pipeline/session_observer.hpp"
#include "pipeline/video_file.hpp"

namespace cp::pipeline {

class OverlayVideo : public SessionObserver {
 public:
  /// overlay.mp4 (or overlay.avi where no MP4 encoder exists) in `dir`.
  OverlayVideo(const std::filesystem::path& dir, double fps, WhenBehind when_behind);
  bool wantsFrames() const override { return true; }
  void onFrame(const cv::Mat& overlay, const TickRecord& tick) override;

 private:
  VideoFile video_;
  cv::Mat frame_;  ///< the overlay with the legend, reused frame to frame
};

class LiveWindow : public SessionObserver {
 public:
  bool wantsFrames() const override { return true; }
  void onFrame(const cv::Mat& overlay, const TickRecord& tick) override;
  void onEnd(const SessionResult& result) override;
  bool stopRequested() const { return stop_; }
  /// True where a window can be shown (a display, and not --headless).
  static bool available(bool headless);

 private:
  std::atomic<bool> stop_{false};
  bool shown_ = false;
};

}  // namespace cp::pipeline
