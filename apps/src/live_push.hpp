#pragma once
// `run` (live camera + real robot), `sim --robot-url` (the same against
// sim-server) and `replay` (recorded footage, controller open loop).
#include <filesystem>
#include <string>

#include "scene.hpp"

namespace cp::app {

struct LiveRunOptions {
  std::string controller = "ours";  // the paper's skill with our documented improvements (control/README.md)
  bool headless = false;
  double wait_timeout = 10.0;   ///< s to see robot and object
};

/// Returns the exit code: 0 delivered, 1 not delivered, 3 runtime fault.
int runLivePush(const Scene& scene, const LiveRunOptions& opts, const std::filesystem::path& out_dir);

struct ReplayOptions {
  std::filesystem::path video;
  std::filesystem::path odometry;   ///< empty: <video dir>/odometry.csv when it exists
  std::filesystem::path background; ///< empty: none (configured radius)
  std::string controller = "ours";  // the paper's skill with our documented improvements (control/README.md)
};

/// Perception on the footage and the controller open loop; writes every
/// output of a push. Returns 0 when the footage was processed.
int runReplay(const Scene& scene, const ReplayOptions& opts, const std::filesystem::path& out_dir);

}  // namespace cp::app
