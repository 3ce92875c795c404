#pragma once
// A scene whose cameras are `sim` (camera.source: sim, the simulated room's
// renderer) driven live against `corridor_push sim-server`: the server lists
// the cameras it serves at GET /sim/cameras (a corridor_push extension of the
// Robotino API, docs/formats.md), so `run --robot-url URL` finds them by
// itself, as the lab guide's stand-in rehearsal expects.
#include "pipeline/scene.hpp"

namespace cp::pipeline {

/// When the scene has a camera whose source is `sim` and its robot is driven
/// over REST (robot.driver robotino_rest, robot.url the sim-server), asks
/// robot.url + /sim/cameras and sets each such camera's source to the stream
/// the server lists for its mount (overhead: /overhead.mjpg, onboard:
/// /cam0.mjpg). Cameras with another source are left as they are; with no
/// `sim` camera nothing is asked. Throws InputError naming the scene file,
/// `camera.source` and the URL when the server does not list its cameras (a
/// real Robotino: 404; give --camera) or lists none of that mount, and
/// RuntimeFault ("robot unreachable") when nothing answers within 2 s.
void useSimServerCameras(Scene& scene);

}  // namespace cp::pipeline
