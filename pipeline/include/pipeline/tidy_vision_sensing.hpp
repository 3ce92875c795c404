#pragma once
// `tidy --sensing vision`: the room through the rendered overhead camera and
// the real perception. Before each plan the overhead view of the world as
// it is now is rendered and every object is read from it by its own tag
// (RoomSighting); each push runs on the rendered camera with a
// VisionTracker following the pushed object's tag, as `sim --sensing
// vision` runs one push.
#include <memory>

#include "pipeline/scene.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_sensing.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

/// InputError naming --sensing when the scene has no overhead camera; the
/// scene's camera files as loadCameraIntrinsics / loadFloorCalibration read
/// them. `scene`, `room` and `world` must outlive the result.
std::unique_ptr<TidySensing> makeVisionTidySensing(const Scene& scene, const TidyRoom& room, sim::World& world);

}  // namespace cp::pipeline
