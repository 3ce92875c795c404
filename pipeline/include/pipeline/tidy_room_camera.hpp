#pragma once
// The room's overhead camera as a tidy run looks through it, the same for
// the rendered camera (`tidy --sensing vision`, tidy_vision_sensing.hpp)
// and the live stream (`run` on a room, tidy_live_sensing.hpp): the
// scene's overhead camera section, its intrinsics and pose over the floor,
// the room's tags as RoomSighting reads them, and the tracker each push
// runs with (the pushed object's own tag).
#include <memory>
#include <string>
#include <vector>

#include "perception/room_tags.hpp"
#include "pipeline/room_sighting.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/vision_tracker.hpp"

namespace cp::pipeline {

/// The scene's overhead camera; InputError starting with `who` (the option
/// or command that needs it) when it has none.
const CameraSection& roomOverheadCamera(const Scene& scene, const std::string& who);

/// Its intrinsics and, when the scene gives it (floor.yaml, or the
/// simulated pose), its pose over the floor.
OverheadCameraSpec roomCameraSpec(const CameraSection& camera);

/// Every object of the room by its own tag, in the room's order: the tag on
/// its top (its height), its radius.
std::vector<perception::RoomTagSpec> roomTagSpecs(const TidyRoom& room);

/// The tracker of a push of object `pushed`: its own tag on its top, its
/// radius known from the room (no footprint needed for it); the camera's
/// pose over the floor the one `sighting` found when `camera` has none (one
/// camera, one pose).
std::unique_ptr<VisionTracker> pushedObjectTracker(const Scene& scene, const TidyRoom& room, int pushed,
                                                   const OverheadCameraSpec& camera, const RoomSighting& sighting);

}  // namespace cp::pipeline
