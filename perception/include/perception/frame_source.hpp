#pragma once
// Frames from anywhere behind one interface: a camera device, a video file
// (stamps from a sidecar file or the frame rate), still images, an MJPEG/HTTP
// URL (a Robotino's /cam0, the simulator's /overhead.mjpg), or the simulator's
// renderer (implemented on the sim side: perception never depends on sim).
#include <opencv2/core.hpp>

#include <filesystem>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "perception/frame_check.hpp"

namespace cp::perception {

struct Frame {
  cv::Mat image;      ///< BGR 8UC3 (or gray), owned by the frame
  double stamp = -1;  ///< seconds: monotonic clock for live sources, media time for files
  int index = -1;     ///< 0, 1, 2, ... in the order read
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Next frame; false at the end of a file, or when a live source delivered
  /// nothing within its timeout (then lastError() says why). Never throws
  /// for a transient fault: the caller decides when "no frames" is fatal.
  virtual bool read(Frame& frame) = 0;
  /// What this source reads, for logs ("video out/run.mp4").
  virtual std::string describe() const = 0;
  /// Why the last read() returned false ("" when it did not, or at end of file).
  virtual std::string lastError() const { return ""; }
  /// True when read() returning false means the end (files), not a stall.
  virtual bool isFinite() const { return false; }

  /// Frames the source read but did not hand out: refused by checkFrame (or
  /// by the header check before decoding), undecodable, or lost to an
  /// exception on a reader thread. read() goes on with the next frame.
  long droppedFrames() const { return dropped_.load(); }
  /// Why the last frame was dropped ("" when none was).
  std::string lastDropReason() const {
    std::lock_guard<std::mutex> lock(drop_mutex_);
    return drop_reason_;
  }

 protected:
  /// Counts a dropped frame; safe from any thread.
  void countDrop(const std::string& reason) {
    std::lock_guard<std::mutex> lock(drop_mutex_);
    drop_reason_ = reason;
    ++dropped_;
  }

 private:
  std::atomic<long> dropped_{0};
  mutable std::mutex drop_mutex_;
  std::string drop_reason_;
};

struct FrameSourceOptions {
  /// Frame rate used for stamps when a file has no sidecar and reports none.
  double fallback_fps = 30.0;
  /// Sidecar timestamps for a video; empty = `<video>.timestamps` when it exists.
  std::filesystem::path timestamps;
  /// Live sources: how long read() waits for a frame (s).
  double timeout = 2.0;
  /// HTTP: how long the reader thread waits on the socket for the next
  /// bytes before it counts the stream as dead and reconnects (s). Separate
  /// from `timeout`: a control loop polls read() every 0.1 s, but a camera
  /// streaming at 7 fps is silent for 140 ms between frames, and a socket
  /// timeout of 0.1 s would drop and re-open the stream after every frame.
  double stream_timeout = 2.0;
  /// HTTP: delay between attempts when the server is unreachable, and between
  /// requests when the URL serves single JPEGs instead of a stream (s).
  double reconnect_interval = 0.5;
  double poll_interval = 0.03;
  /// Device: requested capture size (0 = the driver's default).
  int width = 0, height = 0;
  /// What every frame must satisfy before read() hands it out (checkFrame);
  /// set expected_width/height (FrameLimits::withCamera) to enforce the
  /// calibrated size, and the minimum for the detector's decimation.
  FrameLimits limits;
};

/// Opens `spec`: a device index ("0"), an http(s):// URL, an image file
/// (png/jpg/bmp/pgm/ppm/tif) or a video file. "sim" is not opened here: the
/// simulator provides that FrameSource. Throws cp::InputError naming the
/// source when it does not exist or cannot be opened.
std::unique_ptr<FrameSource> openFrameSource(const std::string& spec, const FrameSourceOptions& options = {});

/// A video file; stamps from the sidecar (one line per frame; the last
/// comma-separated field of each line is the stamp in seconds; lines that do
/// not start with a number, e.g. a header, are skipped) or index / fps.
std::unique_ptr<FrameSource> openVideoFile(const std::filesystem::path& file, const FrameSourceOptions& options = {});
/// Still images in the given order, stamped index / fallback_fps.
std::unique_ptr<FrameSource> openImageFiles(const std::vector<std::filesystem::path>& files,
                                            const FrameSourceOptions& options = {});
/// A camera device (cv::VideoCapture), stamped with the monotonic clock on arrival.
std::unique_ptr<FrameSource> openCameraDevice(int index, const FrameSourceOptions& options = {});
/// An MJPEG stream (multipart/x-mixed-replace) or a URL that serves one JPEG
/// per request (polled), read on a background thread; read() returns the
/// newest frame (older ones are dropped: latency beats completeness in a
/// control loop), stamped with the monotonic clock on arrival.
std::unique_ptr<FrameSource> openHttpStream(const std::string& url, const FrameSourceOptions& options = {});

/// Reads a timestamps sidecar (format above). InputError naming the file and line.
std::vector<double> loadFrameTimestamps(const std::filesystem::path& file);

/// True for file names that openFrameSource treats as still images.
bool isImageFile(const std::filesystem::path& file);

}  // namespace cp::perception
