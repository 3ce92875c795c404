#include "pipeline/recorder.hpp"

#include <opencv2/videoio.hpp>

#include <cctype>
#include <cstdio>
#include <sstream>

#include "core/errors.hpp"

namespace cp::pipeline {

Recorder::Recorder(std::filesystem::path dir, double fps, WhenBehind when_behind)
    : odometry_(dir / "odometry.csv"),
      video_(dir, {{"camera.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1')},
                   {"camera.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}},
             fps, /*with_stamps=*/true, when_behind) {
  if (!odometry_) throw InputError((dir / "odometry.csv").string() + ": cannot write");
  odometry_ << "t,x,y,phi,vx,vy,omega,seq\n";
}

void Recorder::recordFrame(const cv::Mat& frame, double stamp) { video_.write(frame, stamp); }

void Recorder::recordOdometry(double stamp, const std::array<double, 7>& o) {
  char line[256];
  std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.0f\n", stamp, o[0], o[1], o[2], o[3], o[4],
                o[5], o[6]);
  odometry_ << line;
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
