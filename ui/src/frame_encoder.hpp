#pragma once
// The overlay as JPEG for any number of viewers: the control loop hands in a
// BGR frame (one copy, newest wins), one worker thread encodes it, and the
// MJPEG streams wait for a newer JPEG than the one they last sent.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>

namespace cp::ui {

struct EncodedFrame {
  std::uint64_t seq = 0;  ///< 0: no frame yet
  std::shared_ptr<const std::string> jpeg;
};

class FrameEncoder {
 public:
  explicit FrameEncoder(int jpeg_quality);
  ~FrameEncoder();
  FrameEncoder(const FrameEncoder&) = delete;
  FrameEncoder& operator=(const FrameEncoder&) = delete;

  /// Copies the frame and wakes the encoder; a frame not yet encoded is replaced.
  void publish(const cv::Mat& bgr);
  /// The newest JPEG.
  EncodedFrame latest() const;
  /// Waits up to `timeout_s` for a JPEG newer than `after`; returns the newest
  /// (possibly still `after`'s) when the time is up or on shutdown().
  EncodedFrame waitNewer(std::uint64_t after, double timeout_s) const;
  /// Wakes every waiter for good and stops the worker.
  void shutdown();
  bool isShutdown() const;

 private:
  void run();

  int quality_;
  mutable std::mutex mutex_;
  mutable std::condition_variable pending_cv_;  // worker: a new frame or shutdown
  mutable std::condition_variable encoded_cv_;  // streams: a new JPEG or shutdown
  cv::Mat pending_;
  bool has_pending_ = false;
  bool shutdown_ = false;
  EncodedFrame latest_;
  std::thread worker_;
};

}  // namespace cp::ui
