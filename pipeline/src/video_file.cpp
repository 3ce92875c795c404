#include "pipeline/video_file.hpp"

#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>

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
  if (pipe_ && pclose(pipe_) != 0)
    spdlog::error("video {}: the encoder failed (disk full?); the recording is incomplete", codecs_.front().file);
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

std::filesystem::path VideoFile::openedFile() const {
  std::lock_guard lock(mutex_);
  return opened_;
}

namespace {

/// Starts `ffmpeg` reading raw BGR frames of `size` from a pipe; null when
/// the program is missing or does not start.
FILE* openFfmpeg(const std::filesystem::path& file, const cv::Size& size, double fps, const std::string& args) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) return nullptr;
  // An encoder that dies must not take the push with it: a write to its
  // closed pipe fails instead of raising SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  // -xerror: the first write error ends ffmpeg (the pipe then refuses frames
  // while the push runs), and a trailer it cannot write is a non-zero exit;
  // without it ffmpeg encodes on into a full disk and exits 0.
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd,
                "ffmpeg -hide_banner -loglevel error -xerror -y -f rawvideo -pix_fmt bgr24 -s %dx%d -r %.6f -i - %s '%s'",
                size.width, size.height, fps, args.c_str(), file.string().c_str());
  return popen(cmd, "w");
}

}  // namespace

void VideoFile::open(const cv::Size& size) {
  for (const auto& c : codecs_) {
    const auto path = dir_ / c.file;
    bool opened = false;
    if (!c.ffmpeg_args.empty()) {
      pipe_ = openFfmpeg(path, size, fps_, c.ffmpeg_args);
      opened = pipe_ != nullptr;
    } else {
      opened = writer_.open(path.string(), c.fourcc, fps_, size);
    }
    if (opened) {
      {
        std::lock_guard lock(mutex_);
        opened_ = c.file;
      }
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
    if (!writer_.isOpened() && !pipe_) open(item.first.size());
    if (failed_) continue;
    if (written_ % 30 == 0) {
      std::error_code ec;
      const auto space = std::filesystem::space(dir_, ec);
      if (!ec && space.available < kMinFreeBytes) {
        if (!disk_full_) spdlog::error("video {}: disk almost full, recording stops (the push goes on)", codecs_.front().file);
        disk_full_ = true;
      }
    }
    if (disk_full_) continue;
    if (pipe_) {
      const cv::Mat bgr = item.first.isContinuous() ? item.first : item.first.clone();
      const std::size_t bytes = bgr.total() * bgr.elemSize();
      if (bgr.type() != CV_8UC3 || std::fwrite(bgr.data, 1, bytes, pipe_) != bytes) {
        spdlog::error("video {}: the encoder stopped taking frames (disk full?); recording stops (the push goes on)",
                      (dir_ / codecs_.front().file).string());
        failed_ = true;
        continue;
      }
    } else {
      writer_.write(item.first);
    }
    if (with_stamps_) {
      char line[64];
      std::snprintf(line, sizeof line, "%lld,%.6f\n", written_, item.second);
      stamps_ << line << std::flush;
      if (!stamps_) {
        // The sidecar is what replay reads the video's clock from: without it the video is no recording.
        spdlog::error("video {}.timestamps: write failed (disk full?); recording stops (the push goes on)",
                      (dir_ / codecs_.front().file).string());
        failed_ = true;
      }
    }
    ++written_;
  }
}

}  // namespace cp::pipeline
