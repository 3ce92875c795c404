#include "pipeline/recording.hpp"

#include <cstdio>
#include <fstream>

#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"

namespace cp::pipeline {

std::string recordedVideoStem(std::size_t index, const std::string& mount) {
  return index == 0 ? "camera" : "camera_" + mount;
}

RecordingLayout sceneRecordingLayout(const Scene& scene, RecordingClock clock, double overhead_fps,
                                     double onboard_fps) {
  RecordingLayout layout;
  layout.clock = clock;
  const CameraSection* first = scene.fixedCameras().empty() ? &scene.cameras.front() : scene.fixedCameras().front();
  const CameraSection* second = scene.cameras.size() > 1 ? scene.onboardCamera() : nullptr;
  for (const CameraSection* c : {first, second}) {
    if (!c) continue;
    RecordedCamera r;
    r.mount = c->mount;
    r.entry = static_cast<int>(c - scene.cameras.data());
    r.latency = c->latency;
    r.fps = c->onboard() ? onboard_fps : overhead_fps;
    if (!c->intrinsics.empty()) {
      const CameraIntrinsics k = loadCameraIntrinsics(c->intrinsics);
      r.width = k.width, r.height = k.height;
    }
    layout.cameras.push_back(r);
  }
  return layout;
}

void writeRecordingYaml(const std::filesystem::path& dir, const RecordingLayout& layout) {
  const auto file = dir / kRecordingFile;
  std::ofstream out(file);
  out << "# corridor_push recording (docs/formats.md): which file holds which camera of the scene\n"
      << "clock: " << (layout.clock == RecordingClock::Odometry ? "odometry" : "camera") << "\n"
      << "odometry: " << layout.odometry.string() << "\n"
      << "cameras:\n";
  for (const RecordedCamera& c : layout.cameras) {
    char latency[32];
    std::snprintf(latency, sizeof latency, "%.6g", c.latency);
    out << "  - {video: " << c.video.string() << ", timestamps: " << c.timestamps().string() << ", mount: " << c.mount
        << ", entry: " << c.entry << ", latency: " << latency << "}\n";
  }
  out.flush();
  if (!out) throw InputError(file.string() + ": cannot write");
}

RecordingLayout loadRecordingYaml(const std::filesystem::path& dir) {
  const YamlReader root = YamlReader::fromFile(dir / kRecordingFile);
  RecordingLayout layout;
  const std::string clock = root.get<std::string>("clock");
  if (clock == "odometry") layout.clock = RecordingClock::Odometry;
  else if (clock == "camera") layout.clock = RecordingClock::Camera;
  else root.fail("clock", "must be odometry or camera (got '" + clock + "')");
  layout.odometry = root.get<std::string>("odometry", "odometry.csv");
  for (const YamlReader& c : root.sequence("cameras")) {
    RecordedCamera r;
    r.video = c.get<std::string>("video");
    const std::string stamps = c.get<std::string>("timestamps");
    if (stamps != r.timestamps().string()) c.fail("timestamps", "must be the video's name + .timestamps ('" + r.timestamps().string() + "')");
    r.mount = c.get<std::string>("mount");
    if (r.mount != "overhead" && r.mount != "wall" && r.mount != "onboard")
      c.fail("mount", "must be overhead, wall or onboard (got '" + r.mount + "')");
    r.entry = static_cast<int>(c.number("entry", 0, 0, 999));
    r.latency = c.number("latency", 0.0, 0.0, 1.0);
    layout.cameras.push_back(r);
  }
  if (layout.cameras.empty()) root.fail("cameras", "lists no camera");
  root.rejectUnreadKeys();
  return layout;
}

}  // namespace cp::pipeline
