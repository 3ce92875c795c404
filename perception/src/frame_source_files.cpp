// Frame sources backed by files and devices.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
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
  VideoFileSource(const fs::path& file, const FrameSourceOptions& o) : file_(file) {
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
    if (!cap_.read(f.image) || f.image.empty()) return false;
    f.index = next_++;
    const auto i = static_cast<std::size_t>(f.index);
    // Past the sidecar's end (a truncated recording): continue at the frame rate.
    f.stamp = i < stamps_.size()     ? stamps_[i]
              : stamps_.empty()      ? f.index / fps_
                                     : stamps_.back() + (static_cast<double>(i) - (stamps_.size() - 1)) / fps_;
    return true;
  }
  std::string describe() const override { return "video " + file_.string(); }
  bool isFinite() const override { return true; }

 private:
  fs::path file_;
  cv::VideoCapture cap_;
  double fps_ = 30;
  std::vector<double> stamps_;
  int next_ = 0;
};

class ImageFilesSource final : public FrameSource {
 public:
  ImageFilesSource(const std::vector<fs::path>& files, const FrameSourceOptions& o)
      : files_(files), fps_(o.fallback_fps > 0 ? o.fallback_fps : 30.0) {
    for (const auto& f : files_)
      if (!fs::exists(f)) throw InputError("image '" + f.string() + "' does not exist");
  }
  bool read(Frame& f) override {
    if (next_ >= static_cast<int>(files_.size())) return false;
    const fs::path& file = files_[static_cast<std::size_t>(next_)];
    f.image = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (f.image.empty()) throw InputError("image '" + file.string() + "' cannot be read (not an image?)");
    f.index = next_;
    f.stamp = next_ / fps_;
    ++next_;
    return true;
  }
  std::string describe() const override {
    return files_.size() == 1 ? "image " + files_[0].string() : std::to_string(files_.size()) + " images";
  }
  bool isFinite() const override { return true; }

 private:
  std::vector<fs::path> files_;
  double fps_;
  int next_ = 0;
};

class CameraDeviceSource final : public FrameSource {
 public:
  CameraDeviceSource(int index, const FrameSourceOptions& o) : index_(index) {
    if (!cap_.open(index)) throw InputError("camera device " + std::to_string(index) + " cannot be opened");
    if (o.width > 0) cap_.set(cv::CAP_PROP_FRAME_WIDTH, o.width);
    if (o.height > 0) cap_.set(cv::CAP_PROP_FRAME_HEIGHT, o.height);
  }
  bool read(Frame& f) override {
    if (!cap_.read(f.image) || f.image.empty()) {
      error_ = "camera device " + std::to_string(index_) + " delivered no frame";
      return false;
    }
    error_.clear();
    f.stamp = monotonicNow();
    f.index = next_++;
    return true;
  }
  std::string describe() const override { return "camera device " + std::to_string(index_); }
  std::string lastError() const override { return error_; }

 private:
  int index_;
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
