#pragma once
// `replay` of a room's recording (`run` on a scene with `objects:`): the
// room's perception on the recorded overhead camera and odometry, as the
// live run looked at it. The robot's tag fused with the odometry on every
// frame (a tracker of the room's first object, as the live run's looks
// make one), every object by its own tag once a recorded second (the live
// run's glance), written to room_replay.csv.
//
// Not replayed: the pushes. Each push of a room is planned from the room as
// the live run saw it at that moment (the order, the other objects as
// obstacles, the receptacle's goals), and its controller ran against that
// plan; a recording holds the frames and the odometry, not those plans, so
// the controller is not run open loop on a room recording (a log line says
// so, and replay claims no push). Each push's own telemetry and figures are
// the live run's push_<k>_<name>/.
#include <filesystem>

#include "pipeline/live_push.hpp"
#include "pipeline/scene.hpp"

namespace cp::pipeline {

/// `scene` must be a room (objects:). Writes room_replay.csv into `out_dir`;
/// returns 0 when the footage was processed. InputError (exit 2) naming the
/// file for a recording with a hole (openRecording), or the scene with no
/// overhead camera.
int runRoomReplay(const Scene& scene, const ReplayOptions& opts, const std::filesystem::path& out_dir);

}  // namespace cp::pipeline
