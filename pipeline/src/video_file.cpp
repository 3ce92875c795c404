#include "pipeline/video_file.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

namespace cp::pipeline {

VideoFile::VideoFile(std::filesystem::path dir, std::vector<VideoCodec> codecs, double fps, bool with_stamps,
                     WhenBehind when_behind, std::size_t max_queue)
    : dir_(std::move(dir)), codecs_(std::move(codecs)), fps_(fps), with_stamps_(with_stamps),
      when_behind_(when_behind), max_queue_(max_queue),
      thread_([this] { run(); }) {}

VideoFile::~VideoFile() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (dropped_ > 0) spdlog::warn("video {}: {} frames dropped (encoder too slow)", codecs_.front().file, dropped_);
}

void VideoFile::write(const cv::Mat& frame, double stamp) {
  if (frame.empty()) return;
  {
    std::unique_lock lock(mutex_);
    if (when_behind_ == WhenBehind::Wait) room_.wait(lock, [&] { return queue_.size() < max_queue_; });
    if (queue_.size() >= max_queue_) {
      ++dropped_;
      return;
    }
    queue_.emplace_back(frame.clone(), stamp);
  }
  wake_.notify_one();
}

std::size_t VideoFile::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void VideoFile::open(const cv::Size& size) {
  for (const auto& c : codecs_) {
    const auto path = dir_ / c.file;
    if (writer_.open(path.string(), c.fourcc, fps_, size)) {
      if (with_stamps_) {
        stamps_.open(path.string() + ".timestamps");
        stamps_ << "frame,t\n";
      }
      return;
    }
  }
  spdlog::warn("video {}: no encoder available, not recording", codecs_.front().file);
  failed_ = true;
}

void VideoFile::run() {
  for (;;) {
    std::pair<cv::Mat, double> item;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, and everything is written
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    room_.notify_one();
    if (failed_) continue;
    if (!writer_.isOpened()) open(item.first.size());
    if (failed_) continue;
    writer_.write(item.first);
    if (with_stamps_) {
      char line[64];
      std::snprintf(line, sizeof line, "%lld,%.6f\n", written_, item.second);
      stamps_ << line;
    }
    ++written_;
  }
}

}  // namespace cp::pipeline
