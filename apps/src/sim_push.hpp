#pragma once
// `sim` and `demo`: the operator's loop (PushSession) on the in-process
// simulated world, with the camera rendered and the real perception in the
// loop (sensing: vision), or with the noisy / perfect sensing models.
#include <filesystem>
#include <string>

#include "scene.hpp"

namespace cp::app {

struct SimRunOptions {
  std::string controller = "ours";  // the paper's skill with our documented improvements (control/README.md)
  std::string sensing;       ///< empty: the scene's sim.sensing
  bool headless = true;
  bool record_video = true;
};

/// Runs one simulated push; returns the process exit code (0 delivered,
/// 1 not delivered, 3 runtime fault).
int runSimulatedPush(const Scene& scene, const SimRunOptions& opts, const std::filesystem::path& out_dir);

}  // namespace cp::app
