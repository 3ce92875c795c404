#pragma once
// `run` (live camera + real robot), `sim --robot-url` (the same against
// sim-server) and `replay` (recorded footage, controller open loop).
#include <filesystem>
#include <optional>
#include <string>

#include "pipeline/recorder.hpp"

#include "pipeline/push_run.hpp"
#include "pipeline/scene.hpp"

namespace cp::pipeline {

struct LiveRunOptions {
  RunOptions run;
  double wait_timeout = 10.0;   ///< s to see robot and object
  /// Every camera's video, odometry.csv and recording.yaml for replay (nullopt: not recorded).
  std::optional<RecordCodec> record = RecordCodec::Compressed;
};

/// Returns the exit code: 0 delivered, 1 not delivered, 3 runtime fault.
int runLivePush(const Scene& scene, const LiveRunOptions& opts, const std::filesystem::path& out_dir);

struct ReplayOptions {
  RunOptions run;
  std::filesystem::path video;      ///< a recording (directory or video) or any video: openRecording()
  std::filesystem::path odometry;   ///< empty: the recording's odometry.csv when it exists
  std::filesystem::path background; ///< empty: <video dir>/background.png when it exists, else none
};

/// Perception on the footage and the controller open loop; writes every
/// output of a push. Returns 0 when the footage was processed.
int runReplay(const Scene& scene, const ReplayOptions& opts, const std::filesystem::path& out_dir);

}  // namespace cp::pipeline
