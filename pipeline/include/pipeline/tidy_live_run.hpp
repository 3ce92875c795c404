#pragma once
// `run` on a scene with `objects:`: the room tidied live, every object
// delivered one after another as `tidy` does in the simulator
// (tidy_session.hpp), in the live world (tidy_live_world.hpp: the robot
// over REST) as the camera's stream shows it (tidy_live_sensing.hpp).
#include <filesystem>
#include <optional>

#include "pipeline/recorder.hpp"

#include "pipeline/scene.hpp"
#include "pipeline/tidy_session.hpp"

namespace cp::pipeline {

struct LiveTidyOptions {
  TidyOptions tidy;           ///< controller, console, attempts, per-push outputs
  double wait_timeout = 10.0; ///< s to see the robot and the pushed object before each push
  /// The whole run recorded into the outputs as `run` records one push (the
  /// overhead camera's video and its timestamps, odometry.csv,
  /// recording.yaml): every look and every push; nullopt: not recorded.
  std::optional<RecordCodec> record = RecordCodec::Compressed;
};

/// Writes summary.json, tidy.csv, room.png (and each push's outputs) into
/// `out_dir` as `tidy` does, and the recording (LiveTidyOptions::record). Returns 0 every object delivered, 1 some not,
/// 3 runtime fault (the robot stopped first); InputError (exit 2) naming
/// the key or option for bad input, before the robot is sent anything.
int runLiveTidy(const Scene& scene, const LiveTidyOptions& opts, const std::filesystem::path& out_dir);

}  // namespace cp::pipeline
