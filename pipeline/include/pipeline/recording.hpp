#pragma once
// The layout of a recording directory, shared by the Recorder that writes it
// and `replay` that reads it: one video per camera of the scene (camera.mkv
// for the overhead or only camera, camera_onboard.mkv for the camera on the
// robot beside an overhead one), each with its `.timestamps` sidecar,
// odometry.csv, and recording.yaml saying which file is which camera and
// what paced the loop. A recording without recording.yaml (older, or any
// video) is camera.mkv alone, paced by its frames.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/scene.hpp"

namespace cp::pipeline {

/// What paced the recorded loop, and so paces its replay: one tick per
/// odometry sample (the lockstep simulation logs one per control tick) or
/// one per frame of the first camera (a live loop waits for its camera).
enum class RecordingClock { Odometry, Camera };

struct RecordedCamera {
  std::string mount = "overhead";  ///< overhead | wall | onboard
  /// The scene's camera entry: its index in `cameras:` (0: `camera:`).
  int entry = 0;
  /// s: how long before its stamp each frame was taken (0 when the stamps are exposure times, as in simulation).
  double latency = 0.0;
  std::filesystem::path video;  ///< the file's name in the recording (camera.mkv, camera_onboard.mkv)
  int width = 0, height = 0;    ///< px (the camera's intrinsics), for the space a recording needs
  double fps = 30.0;            ///< frames per second the camera delivers

  std::filesystem::path timestamps() const { return video.string() + ".timestamps"; }
};

struct RecordingLayout {
  RecordingClock clock = RecordingClock::Camera;
  std::vector<RecordedCamera> cameras;  ///< the overhead one first when there is one
  std::filesystem::path odometry = "odometry.csv";
};

inline constexpr const char* kRecordingFile = "recording.yaml";

/// Every recorded stamp is written to the microsecond (%.6f: odometry.csv,
/// the videos' .timestamps). The vision tracker takes its stamps on that
/// clock live as in replay, so that a decision at a time threshold (an
/// object unseen for exactly 0.2 s, say) goes the same way in both.
inline double onRecordedClock(double t) { return std::round(t * 1e6) / 1e6; }

/// The base name of the `index`-th recorded camera's video: "camera" for the
/// first (as a one-camera recording always was), "camera_<mount>" after it.
std::string recordedVideoStem(std::size_t index, const std::string& mount);

/// The scene's cameras as a recording holds them (the overhead one first),
/// video names still to be chosen by the recorder's codec. Frames are
/// stamped with their arrival, live and simulated alike, so each camera's
/// latency is recorded. `*_fps`: frames per second of a camera of that mount.
RecordingLayout sceneRecordingLayout(const Scene& scene, RecordingClock clock, double overhead_fps,
                                     double onboard_fps);

/// Writes <dir>/recording.yaml; InputError naming it when it cannot be written.
void writeRecordingYaml(const std::filesystem::path& dir, const RecordingLayout& layout);

/// Reads <dir>/recording.yaml (paths stay relative to `dir`); InputError
/// naming the file and key on anything malformed.
RecordingLayout loadRecordingYaml(const std::filesystem::path& dir);

}  // namespace cp::pipeline
