#include "pipeline/recorder.hpp"

#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <sstream>

#include "core/errors.hpp"

namespace cp::pipeline {

namespace {

std::vector<VideoCodec> codecsFor(RecordCodec codec) {
  if (codec == RecordCodec::Lossless)
    return {{"camera.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1')},
            {"camera.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}};
  // CRF 14 is well below x264's "visually lossless" 18; veryfast keeps a 720p stream
  // well inside one core. Replayed estimates: median 1.6 mm, p99 2.3 mm from the live ones (tests/apps; CRF 16: 2.2 mm median).
  return {{"camera.mkv", cv::VideoWriter::fourcc('H', '2', '6', '4'), "-c:v libx264 -preset veryfast -crf 14 -pix_fmt yuv420p"},
          {"camera.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}};
}

/// Bytes per second at 720p and 30 fps, measured (README, tests/apps).
double bytesPerSecond(RecordCodec codec, double fps) {
  return (codec == RecordCodec::Lossless ? 36e6 : 1.5e6) * fps / 30.0;
}

}  // namespace

RecordCodec parseRecordCodec(const std::string& text, const std::string& option) {
  if (text == "compressed" || text.empty()) return RecordCodec::Compressed;
  if (text == "lossless") return RecordCodec::Lossless;
  throw InputError(option + ": must be compressed or lossless (got '" + text + "')");
}

void checkRecordingSpace(const std::filesystem::path& dir, RecordCodec codec, double fps) {
  std::error_code ec;
  const auto space = std::filesystem::space(dir, ec);
  if (ec) return;  // unknown: record, and stop when the disk fills
  const double hour = 3600.0 * bytesPerSecond(codec, fps);
  if (static_cast<double>(space.available) < hour) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "%s: %.1f GB free, an hour of %s recording needs %.1f GB (use --out elsewhere%s)",
                  dir.string().c_str(), space.available / 1e9,
                  codec == RecordCodec::Lossless ? "lossless" : "compressed", hour / 1e9,
                  codec == RecordCodec::Lossless ? ", or --record compressed" : "");
    throw InputError(msg);
  }
}

Recorder::Recorder(std::filesystem::path dir, double fps, WhenBehind when_behind, RecordCodec codec)
    : odometry_file_(dir / "odometry.csv"), odometry_(odometry_file_),
      video_(dir, codecsFor(codec), fps, /*with_stamps=*/true, when_behind) {
  if (!odometry_) throw InputError(odometry_file_.string() + ": cannot write");
  odometry_ << "t,x,y,phi,vx,vy,omega,seq\n";
}

void Recorder::recordFrame(const cv::Mat& frame, double stamp) {
  if (recording_) video_.write(frame, stamp);
}

void Recorder::recordOdometry(double stamp, const std::array<double, 7>& o) {
  if (!recording_) return;
  char line[256];
  std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.0f\n", stamp, o[0], o[1], o[2], o[3], o[4],
                o[5], o[6]);
  odometry_ << line;
  if (odometry_) return;
  // A recording is for replay later; the push it records is what matters now.
  const int err = errno;
  spdlog::error("{}: write failed ({}); recording stops (the push goes on)", odometry_file_.string(),
                std::strerror(err));
  recording_ = false;
}

std::vector<std::pair<double, std::array<double, 7>>> loadOdometryCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open odometry file");
  std::vector<std::pair<double, std::array<double, 7>>> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) {
      try {
        v.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw InputError(file.string() + ":" + std::to_string(line_no) + ": not a number: '" + cell + "'");
      }
    }
    if (v.size() != 8)
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": expected 8 columns (t,x,y,phi,vx,vy,omega,seq)");
    out.push_back({v[0], {v[1], v[2], v[3], v[4], v[5], v[6], v[7]}});
  }
  return out;
}

}  // namespace cp::pipeline
