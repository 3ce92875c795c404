#pragma once
// The room `corridor_push sim-server` serves from a scene: the same map,
// object, movers and cameras as `sim` and `demo` (makeSimulatedRoom), held
// as a sim::ServedRoom for sim::serveRoom.
#include <filesystem>
#include <memory>

#include "sim/served_room.hpp"

namespace cp::pipeline {

/// Loads the scene `file` (the one validating load, loadScene) and builds its
/// room: the world at the scene's start poses with its movers, and, when
/// `with_camera`, its overhead camera (/overhead.jpg) and its camera on the
/// robot (/cam0), each with the scene's latency. Throws cp::InputError naming
/// the file and the key on a bad scene.
std::unique_ptr<sim::ServedRoom> sceneServedRoom(const std::filesystem::path& file, bool with_camera);

}  // namespace cp::pipeline
