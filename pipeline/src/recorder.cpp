#include "pipeline/recorder.hpp"

#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>

#include "core/errors.hpp"

namespace cp::pipeline {

namespace {

std::vector<VideoCodec> codecsFor(RecordCodec codec, const std::string& stem) {
  if (codec == RecordCodec::Lossless)
    return {{stem + ".mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1')},
            {stem + ".avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}};
  // CRF 14 is well below x264's "visually lossless" 18; veryfast keeps a 720p stream
  // well inside one core. 4:4:4, not 4:2:0: chroma subsampling moved the edge of a
  // coloured object by a pixel, and the object's footprint with it (3.8 mm on the
  // embedded scene; 4:4:4: 0.1 mm median, 0.5 mm p99, tests/apps), and the file is
  // smaller too (18.6 MB against 55.5 MB for the embedded scene's 37 s at 15 fps).
  return {{stem + ".mkv", cv::VideoWriter::fourcc('H', '2', '6', '4'), "-c:v libx264 -preset veryfast -crf 14 -pix_fmt yuv444p"},
          {stem + ".avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}};
}

/// Bytes per second of one camera, from those measured at 720p and 30 fps
/// (README, tests/apps); a camera of unknown size counts as 720p.
double bytesPerSecond(RecordCodec codec, const RecordedCamera& c) {
  const double pixels = c.width > 0 && c.height > 0 ? static_cast<double>(c.width) * c.height : 1280.0 * 720.0;
  return (codec == RecordCodec::Lossless ? 36e6 : 1.5e6) * pixels / (1280.0 * 720.0) * c.fps / 30.0;
}

}  // namespace

RecordCodec parseRecordCodec(const std::string& text, const std::string& option) {
  if (text == "compressed" || text.empty()) return RecordCodec::Compressed;
  if (text == "lossless") return RecordCodec::Lossless;
  throw InputError(option + ": must be compressed or lossless (got '" + text + "')");
}

void checkRecordingSpace(const std::filesystem::path& dir, RecordCodec codec, const RecordingLayout& layout,
                         double seconds) {
  std::error_code ec;
  const auto space = std::filesystem::space(dir, ec);
  if (ec) return;  // unknown: record, and stop when the disk fills
  double per_second = 0.0;
  for (const RecordedCamera& c : layout.cameras) per_second += bytesPerSecond(codec, c);
  const double needed = seconds * per_second;
  if (static_cast<double>(space.available) < needed) {
    char msg[320];
    std::snprintf(msg, sizeof msg, "%s: %.1f GB free, %.0f s of %s recording needs %.1f GB (use --out elsewhere%s)",
                  dir.string().c_str(), space.available / 1e9, seconds,
                  codec == RecordCodec::Lossless ? "lossless" : "compressed", needed / 1e9,
                  codec == RecordCodec::Lossless ? ", or --record compressed" : "");
    throw InputError(msg);
  }
}

Recorder::Recorder(std::filesystem::path dir, RecordingLayout layout, WhenBehind when_behind, RecordCodec codec)
    : dir_(std::move(dir)), layout_(std::move(layout)), odometry_file_(dir_ / layout_.odometry),
      odometry_(odometry_file_) {
  if (!odometry_) throw InputError(odometry_file_.string() + ": cannot write");
  odometry_ << kOdometryHeader << "\n";
  for (std::size_t i = 0; i < layout_.cameras.size(); ++i) {
    RecordedCamera& c = layout_.cameras[i];
    const auto codecs = codecsFor(codec, recordedVideoStem(i, c.mount));
    c.video = codecs.front().file;  // until the encoder says which it took
    videos_.push_back(std::make_unique<VideoFile>(dir_, codecs, c.fps, /*with_stamps=*/true, when_behind));
  }
  writeRecordingYaml(dir_, layout_);
}

Recorder::~Recorder() {
  RecordingLayout written = layout_;
  written.cameras.clear();
  for (std::size_t i = 0; i < videos_.size(); ++i) {
    const std::filesystem::path file = videos_[i]->openedFile();
    videos_[i].reset();  // writes what is queued, closes the file
    if (file.empty()) {
      spdlog::warn("recording: camera {} ({}) delivered no frame; {} leaves it out", i, layout_.cameras[i].mount,
                   kRecordingFile);
      continue;
    }
    written.cameras.push_back(layout_.cameras[i]);
    written.cameras.back().video = file;
  }
  try {
    writeRecordingYaml(dir_, written);
  } catch (const std::exception& e) {
    spdlog::error("{} (the recording's videos stay; replay them with --video)", e.what());
  }
}

int Recorder::cameraIndex(const std::string& mount) const {
  for (std::size_t i = 0; i < layout_.cameras.size(); ++i)
    if (layout_.cameras[i].mount == mount) return static_cast<int>(i);
  return -1;
}

void Recorder::recordFrame(std::size_t camera, const cv::Mat& frame, double stamp) {
  if (recording_ && camera < videos_.size()) videos_[camera]->write(frame, stamp);
}

void Recorder::recordOdometry(double stamp, const std::array<double, 7>& o) {
  if (!recording_) return;
  // odometry.csv's stamps rise (loadOdometryCsv): a sample already written
  // (a later state source of the same run, such as each look and each push
  // of a room, sees the robot's latest sample again) is not written twice.
  if (onRecordedClock(stamp) <= last_odometry_stamp_) return;
  last_odometry_stamp_ = onRecordedClock(stamp);
  // The stamp as the videos' sidecars print theirs (a frame and the sample of
  // its tick read back equal); the pose to the nanometre: replay feeds these
  // very numbers to the estimator, and an onboard fix lever-arms the yaw.
  char line[320];
  std::snprintf(line, sizeof line, "%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.0f\n", stamp, o[0], o[1], o[2], o[3], o[4],
                o[5], o[6]);
  odometry_ << line;
  if (odometry_) return;
  // A recording is for replay later; the push it records is what matters now.
  const int err = errno;
  spdlog::error("{}: write failed ({}); recording stops (the push goes on)", odometry_file_.string(),
                std::strerror(err));
  recording_ = false;
}

namespace {

/// One cell as a finite number, the whole cell (no trailing text); nullopt otherwise.
std::optional<double> finiteCell(const std::string& cell) {
  if (cell.empty() || std::isspace(static_cast<unsigned char>(cell.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

bool odometryCsvHasNoSample(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kOdometryHeader) return false;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) return false;
  return true;
}

std::vector<std::pair<double, std::array<double, 7>>> loadOdometryCsv(const std::filesystem::path& file) {
  static const char* const kColumns[8] = {"t", "x", "y", "phi", "vx", "vy", "omega", "seq"};
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open odometry file");
  auto fail = [&](int line_no, const std::string& why) {
    throw InputError(file.string() + ":" + std::to_string(line_no) + ": " + why);
  };
  std::vector<std::pair<double, std::array<double, 7>>> out;
  std::string line;
  int line_no = 0, last_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      if (line != kOdometryHeader)
        fail(1, std::string("expected the header ") + kOdometryHeader + " (got '" + line.substr(0, 80) + "')");
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // a blank line holds no sample
    std::stringstream ss(line);
    std::string cell;
    std::array<double, 8> v{};
    std::size_t n = 0;
    while (std::getline(ss, cell, ',')) {
      if (n == v.size()) fail(line_no, "more than 8 columns (t,x,y,phi,vx,vy,omega,seq)");
      const std::optional<double> x = finiteCell(cell);
      if (!x) fail(line_no, std::string(kColumns[n]) + ": not a finite number: '" + cell.substr(0, 40) + "'");
      v[n++] = *x;
    }
    if (n != v.size() || (!line.empty() && line.back() == ','))
      fail(line_no, "expected 8 columns (t,x,y,phi,vx,vy,omega,seq), got " + std::to_string(n));
    if (!(v[7] >= 0.0 && v[7] <= 9007199254740992.0 && v[7] == std::floor(v[7])))
      fail(line_no, "seq: must be a whole number >= 0 (got '" + cell.substr(0, 40) + "')");
    if (!out.empty() && !(v[0] > out.back().first)) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "t %.6f %s line %d's %.6f (the samples must be in time order, each stamp once)",
                    v[0], v[0] == out.back().first ? "repeats" : "is before", last_line, out.back().first);
      fail(line_no, msg);
    }
    out.push_back({v[0], {v[1], v[2], v[3], v[4], v[5], v[6], v[7]}});
    last_line = line_no;
  }
  if (line_no == 0) throw InputError(file.string() + ": empty (expected the header " + kOdometryHeader + " and samples)");
  if (out.empty()) throw InputError(file.string() + ": no sample after the header (line 1)");
  return out;
}

}  // namespace cp::pipeline
