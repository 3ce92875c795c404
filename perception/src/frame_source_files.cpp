// Frame sources backed by files and devices.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <fstream>
#include <sstream>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "perception/frame_source.hpp"

namespace cp::perception {
namespace fs = std::filesystem;

bool isImageFile(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".tif", ".tiff"})
    if (ext == e) return true;
  return false;
}

std::vector<double> loadFrameTimestamps(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open timestamps file");
  std::vector<double> stamps;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const char c0 = line[first];
    if (!(std::isdigit(static_cast<unsigned char>(c0)) || c0 == '-' || c0 == '+' || c0 == '.')) continue;  // header, comment
    const std::string field = line.substr(line.find_last_of(',') == std::string::npos ? 0 : line.find_last_of(',') + 1);
    std::istringstream is(field);
    double t = 0;
    if (!(is >> t) || !std::isfinite(t))
      throw InputError(file.string() + ": line " + std::to_string(lineno) + ": not a timestamp: '" + line + "'");
    if (!stamps.empty() && t < stamps.back())
      throw InputError(file.string() + ": line " + std::to_string(lineno) + ": timestamps must not decrease");
    stamps.push_back(t);
  }
  return stamps;
}

namespace {

class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(const fs::path& file, const FrameSourceOptions& o) : file_(file), limits_(o.limits) {
    if (!fs::exists(file)) throw InputError("video '" + file.string() + "' does not exist");
    // FFmpeg only: the other backends (GStreamer, image sequences) guess at
    // names and spam the log for a file that is not a video.
    if (!cap_.open(file.string(), cv::CAP_FFMPEG)) throw InputError("video '" + file.string() + "' cannot be opened (not a video?)");
    fps_ = cap_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0.0) || !std::isfinite(fps_)) fps_ = o.fallback_fps;
    fs::path sidecar = o.timestamps;
    if (sidecar.empty() && fs::exists(file.string() + ".timestamps")) sidecar = file.string() + ".timestamps";
    if (!sidecar.empty()) stamps_ = loadFrameTimestamps(sidecar);
  }
  bool read(Frame& f) override {
    // A bad frame is dropped and the next one read: a video cannot change
    // size mid-file in practice, so a run of bad frames ends with the file.
    for (;;) {
      cv::Mat image;
      try {
        if (!cap_.read(image) || image.empty()) return false;
      } catch (const std::exception& e) {
        error_ = "video " + file_.string() + ": " + e.what();
        return false;
      }
      const int index = next_++;
      if (const auto bad = checkFrame(image, limits_)) {
        countDrop("video " + file_.string() + " frame " + std::to_string(index) + ": " + *bad);
        continue;
      }
      f.image = image;
      f.index = index;
      const auto i = static_cast<std::size_t>(f.index);
      // Past the sidecar's end (a truncated recording): continue at the frame rate.
      f.stamp = i < stamps_.size()     ? stamps_[i]
                : stamps_.empty()      ? f.index / fps_
                                       : stamps_.back() + (static_cast<double>(i) - (stamps_.size() - 1)) / fps_;
      return true;
    }
  }
  std::string lastError() const override { return error_; }
  std::string describe() const override { return "video " + file_.string(); }
  bool isFinite() const override { return true; }

 private:
  fs::path file_;
  FrameLimits limits_;
  cv::VideoCapture cap_;
  std::string error_;
  double fps_ = 30;
  std::vector<double> stamps_;
  int next_ = 0;
};

class ImageFilesSource final : public FrameSource {
 public:
  ImageFilesSource(const std::vector<fs::path>& files, const FrameSourceOptions& o)
      : files_(files), fps_(o.fallback_fps > 0 ? o.fallback_fps : 30.0), limits_(o.limits) {
    for (const auto& f : files_)
      if (!fs::exists(f)) throw InputError("image '" + f.string() + "' does not exist");
  }
  /// The next image that passes the frame check; a refused one is counted and skipped.
  bool read(Frame& f) override {
    while (next_ < static_cast<int>(files_.size())) {
      const int index = next_++;
      const fs::path& file = files_[static_cast<std::size_t>(index)];
      std::string reason;
      cv::Mat image = readChecked(file, reason);
      if (image.empty()) {
        countDrop("image '" + file.string() + "': " + reason);
        continue;
      }
      f.image = image;
      f.index = index;
      f.stamp = index / fps_;
      return true;
    }
    return false;
  }
  std::string describe() const override {
    return files_.size() == 1 ? "image " + files_[0].string() : std::to_string(files_.size()) + " images";
  }
  bool isFinite() const override { return true; }

 private:
  /// Checks the header's claimed size before decoding (a PNG or JPEG may
  /// claim 60000x60000 in a few bytes), then the decoded frame. Returns an
  /// empty Mat with `reason` for a refused frame; throws InputError for a
  /// file that is not an image at all.
  cv::Mat readChecked(const fs::path& file, std::string& reason) const {
    std::error_code ec;
    const auto bytes_on_disk = fs::file_size(file, ec);
    if (ec) throw InputError("image '" + file.string() + "' cannot be read: " + ec.message());
    if (bytes_on_disk == 0) throw InputError("image '" + file.string() + "' is empty");
    if (bytes_on_disk > kMaxFileBytes) {
      reason = "file of " + std::to_string(bytes_on_disk) + " bytes is larger than " + std::to_string(kMaxFileBytes);
      return {};
    }
    std::ifstream in(file, std::ios::binary);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(bytes_on_disk));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
      throw InputError("image '" + file.string() + "' cannot be read");
    std::string header_error;
    if (const auto header = readImageHeader(bytes.data(), bytes.size(), header_error)) {
      if (const auto bad = checkFrameSize(header->width, header->height, limits_)) {
        reason = header->format + " header: " + *bad;
        return {};
      }
    }
    cv::Mat image;
    try {
      image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    } catch (const std::exception& e) {  // OpenCV refuses > 2^30 pixels in formats we do not pre-check
      reason = std::string("decoder: ") + e.what();
      return {};
    }
    if (image.empty()) throw InputError("image '" + file.string() + "' cannot be read (not an image?)");
    if (const auto bad = checkFrame(image, limits_)) {
      reason = *bad;
      return {};
    }
    return image;
  }

  static constexpr std::uintmax_t kMaxFileBytes = 512u << 20;
  std::vector<fs::path> files_;
  double fps_;
  FrameLimits limits_;
  int next_ = 0;
};

class CameraDeviceSource final : public FrameSource {
 public:
  CameraDeviceSource(int index, const FrameSourceOptions& o) : index_(index), limits_(o.limits) {
    if (!cap_.open(index)) throw InputError("camera device " + std::to_string(index) + " cannot be opened");
    if (o.width > 0) cap_.set(cv::CAP_PROP_FRAME_WIDTH, o.width);
    if (o.height > 0) cap_.set(cv::CAP_PROP_FRAME_HEIGHT, o.height);
  }
  bool read(Frame& f) override {
    // A few bad frames in a row are dropped; a camera delivering only bad
    // frames is reported like a camera delivering none.
    for (int attempt = 0; attempt < kMaxBadFramesPerRead; ++attempt) {
      cv::Mat image;
      try {
        if (!cap_.read(image) || image.empty()) {
          error_ = "camera device " + std::to_string(index_) + " delivered no frame";
          return false;
        }
      } catch (const std::exception& e) {
        error_ = "camera device " + std::to_string(index_) + ": " + e.what();
        return false;
      }
      if (const auto bad = checkFrame(image, limits_)) {
        countDrop("camera device " + std::to_string(index_) + ": " + *bad);
        continue;
      }
      error_.clear();
      f.image = image;
      f.stamp = monotonicNow();
      f.index = next_++;
      return true;
    }
    error_ = "camera device " + std::to_string(index_) + " delivered only bad frames (" + lastDropReason() + ")";
    return false;
  }
  std::string describe() const override { return "camera device " + std::to_string(index_); }
  std::string lastError() const override { return error_; }

 private:
  static constexpr int kMaxBadFramesPerRead = 10;
  int index_;
  FrameLimits limits_;
  cv::VideoCapture cap_;
  int next_ = 0;
  std::string error_;
};

}  // namespace

std::unique_ptr<FrameSource> openVideoFile(const fs::path& file, const FrameSourceOptions& o) {
  return std::make_unique<VideoFileSource>(file, o);
}
std::unique_ptr<FrameSource> openImageFiles(const std::vector<fs::path>& files, const FrameSourceOptions& o) {
  return std::make_unique<ImageFilesSource>(files, o);
}
std::unique_ptr<FrameSource> openCameraDevice(int index, const FrameSourceOptions& o) {
  return std::make_unique<CameraDeviceSource>(index, o);
}

std::unique_ptr<FrameSource> openFrameSource(const std::string& spec, const FrameSourceOptions& o) {
  if (spec.empty()) throw InputError("camera source is empty");
  if (std::all_of(spec.begin(), spec.end(), [](unsigned char c) { return std::isdigit(c); }))
    return openCameraDevice(std::stoi(spec), o);
  if (spec.rfind("http://", 0) == 0 || spec.rfind("https://", 0) == 0) return openHttpStream(spec, o);
  if (spec == "sim")
    throw InputError("camera source 'sim' is the simulator's renderer: it is created by the simulation, not opened");
  if (isImageFile(spec)) return openImageFiles({spec}, o);
  return openVideoFile(spec, o);
}

}  // namespace cp::perception
