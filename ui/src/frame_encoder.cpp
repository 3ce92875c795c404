#include "frame_encoder.hpp"

#include <chrono>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace cp::ui {

FrameEncoder::FrameEncoder(int jpeg_quality)
    : quality_(jpeg_quality), worker_([this] { run(); }) {}

FrameEncoder::~FrameEncoder() { shutdown(); }

void FrameEncoder::publish(const cv::Mat& bgr) {
  if (bgr.empty()) return;
  std::lock_guard lock(mutex_);
  if (shutdown_) return;
  bgr.copyTo(pending_);  // reuses pending_'s buffer when the size is unchanged
  has_pending_ = true;
  pending_cv_.notify_one();
}

EncodedFrame FrameEncoder::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

EncodedFrame FrameEncoder::waitNewer(std::uint64_t after, double timeout_s) const {
  std::unique_lock lock(mutex_);
  encoded_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                       [&] { return shutdown_ || latest_.seq > after; });
  return latest_;
}

void FrameEncoder::shutdown() {
  {
    std::lock_guard lock(mutex_);
    shutdown_ = true;
  }
  pending_cv_.notify_all();
  encoded_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

bool FrameEncoder::isShutdown() const {
  std::lock_guard lock(mutex_);
  return shutdown_;
}

void FrameEncoder::run() {
  cv::Mat frame;
  std::vector<unsigned char> bytes;
  const std::vector<int> params{cv::IMWRITE_JPEG_QUALITY, quality_};
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      pending_cv_.wait(lock, [&] { return shutdown_ || has_pending_; });
      if (shutdown_) return;
      cv::swap(frame, pending_);  // take the frame; the loop's next copy goes into the old buffer
      has_pending_ = false;
    }
    if (!cv::imencode(".jpg", frame, bytes, params)) continue;
    auto jpeg = std::make_shared<const std::string>(bytes.begin(), bytes.end());
    {
      std::lock_guard lock(mutex_);
      latest_.jpeg = std::move(jpeg);
      ++latest_.seq;
    }
    encoded_cv_.notify_all();
  }
}

}  // namespace cp::ui
