#pragma once
// The /video.mjpg viewers on the server's one thread: each stream writes a
// part (boundary, JPEG, CRLF) when a newer frame than its last is there and
// its pacing allows, and otherwise suspends its connection instead of
// waiting, so no viewer ever holds the thread that reads requests. wake(),
// called every few milliseconds from the console's housekeeping thread,
// resumes the streams that have something to send or whose viewer left.
#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "frame_encoder.hpp"

struct MHD_Connection;
struct MHD_Response;

namespace cp::ui {

inline constexpr const char* kMjpegBoundary = "cpconsoleframe";

class MjpegStreams {
 public:
  MjpegStreams(FrameEncoder& encoder, int max_streams, double max_fps);
  ~MjpegStreams();
  MjpegStreams(const MjpegStreams&) = delete;
  MjpegStreams& operator=(const MjpegStreams&) = delete;

  /// A stream's response for `connection` (socket `fd`, watched for the
  /// viewer hanging up while the stream waits), or nullptr when
  /// max_streams viewers are open or after shutdown().
  MHD_Response* open(MHD_Connection* connection, int fd);
  /// Resumes each waiting stream that can send a part at `now` (s,
  /// monotonic), whose viewer hung up, or all of them after shutdown().
  void wake(double now);
  /// Ends every stream (each sends the end of its body once resumed).
  void shutdown();
  int viewers() const;

 private:
  struct Stream;
  static ssize_t read(void* cls, std::uint64_t pos, char* buf, std::size_t max);
  static void release(void* cls);
  static ssize_t fill(Stream& s, char* buf, std::size_t max);

  FrameEncoder& encoder_;
  int max_streams_;
  double period_s_;
  mutable std::mutex mutex_;
  std::vector<Stream*> streams_;
  bool closed_ = false;
};

}  // namespace cp::ui
