#pragma once
// A video written on its own thread, so that encoding (several ms per 720p
// frame) never delays the control loop. Frames queue up to a bound; when the
// encoder falls behind, a live loop drops the newest frame (counted) rather
// than lose time, while a lockstep simulation, which has no clock to keep,
// waits so that nothing is lost. Optionally writes a timestamps sidecar (<video>.timestamps,
// one line per frame actually written) that perception's video source reads.
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace cp::pipeline {

enum class WhenBehind { Drop, Wait };

struct VideoCodec {
  std::string file;  ///< file name; its extension must suit the codec
  int fourcc;
  /// Non-empty: encode with the `ffmpeg` program instead of cv::VideoWriter,
  /// raw BGR frames on its standard input, these output options ("-c:v
  /// libx264 -crf 10"): OpenCV 4.6 offers no way to set an encoder's quality.
  std::string ffmpeg_args = {};
};

class VideoFile {
 public:
  /// `codecs` are tried in order when the first frame arrives (its size
  /// fixes the video's). `with_stamps` writes the sidecar.
  VideoFile(std::filesystem::path dir, std::vector<VideoCodec> codecs, double fps, bool with_stamps,
            WhenBehind when_behind, std::size_t max_queue = 32);
  ~VideoFile();  ///< writes what is queued, then closes
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  /// Queues a copy of the frame (the caller may draw on its own afterwards).
  void write(const cv::Mat& frame, double stamp = 0.0);
  std::size_t dropped() const;
  /// The file the encoder opened (one of the codecs' names), empty before
  /// the first frame or when no encoder could open it.
  std::filesystem::path openedFile() const;
  /// Below this much free space the video stops growing (the push goes on).
  static constexpr std::uintmax_t kMinFreeBytes = 200u << 20;

 private:
  void run();
  void open(const cv::Size& size);

  std::filesystem::path dir_;
  std::vector<VideoCodec> codecs_;
  double fps_;
  bool with_stamps_;
  WhenBehind when_behind_;
  std::size_t max_queue_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, room_;
  std::deque<std::pair<cv::Mat, double>> queue_;
  bool closing_ = false;
  std::size_t dropped_ = 0;
  std::filesystem::path opened_;  ///< guarded by mutex_
  // Writer thread only:
  cv::VideoWriter writer_;
  FILE* pipe_ = nullptr;  ///< the ffmpeg process, when the codec asks for it
  std::ofstream stamps_;
  bool failed_ = false;
  bool disk_full_ = false;
  long long written_ = 0;
  std::thread thread_;
};

}  // namespace cp::pipeline
