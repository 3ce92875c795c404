#pragma once
// `sim` and `demo`: the push on the in-process simulated world, in
// lockstep, with the camera rendered and the real perception in the loop
// (sensing: vision), or with the noisy / perfect sensing models.
#include <filesystem>
#include <optional>
#include <string>

#include "pipeline/recorder.hpp"

#include "pipeline/push_run.hpp"
#include "pipeline/scene.hpp"

namespace cp::pipeline {

struct SimRunOptions {
  RunOptions run;
  std::string sensing;   ///< empty: the scene's sim.sensing
  /// Record every camera (camera.mkv, camera_onboard.mkv), the odometry and
  /// recording.yaml for replay; off by default:
  /// the simulated world can be rendered again from its seed.
  std::optional<RecordCodec> record;
};

/// Runs one simulated push; returns the process exit code (0 delivered,
/// 1 not delivered, 3 runtime fault).
int runSimulatedPush(const Scene& scene, const SimRunOptions& opts, const std::filesystem::path& out_dir);

}  // namespace cp::pipeline
