#include "pipeline/sim_server_room.hpp"

#include <spdlog/spdlog.h>

#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"

namespace cp::pipeline {

std::unique_ptr<sim::ServedRoom> sceneServedRoom(const std::filesystem::path& file, bool with_camera) {
  auto room = std::make_unique<sim::ServedRoom>();
  const Scene scene = loadScene(file);
  auto sim_room = makeSimulatedRoom(scene, with_camera);
  room->map = std::move(sim_room->map);
  room->has_map = true;
  // The world points at the room's own map (the served room outlives sim_room).
  room->world = std::make_unique<sim::World>(scene.sim.world, *sim_room->object, &room->map, scene.sim.robot_start,
                                             bodyOriginFor(*sim_room->object, scene.sim.object_start),
                                             scene.sim.seed);
  // The scene's people and robots walk here too (and are drawn by its cameras).
  addSceneMovers(scene, *room->world);
  if (sim_room->renderer) {
    room->renderer = std::move(sim_room->renderer);
    room->renderer->setMap(&room->map);
  }
  // A camera on the robot in the scene (camera.mount: onboard, or one of
  // `cameras:`): served as /cam0 and /cam0.mjpg, as a Robotino serves its own.
  room->onboard = std::move(sim_room->onboard);
  room->onboard_fps = scene.sim.onboard_fps;
  if (const CameraSection* c = scene.overheadCamera()) room->overhead_latency = c->latency;
  if (const CameraSection* c = scene.onboardCamera()) room->onboard_latency = c->latency;
  spdlog::info("sim-server: scene {} (object {}, {} mover(s))", file.string(), sim_room->object->name,
               scene.sim.movers.size());
  return room;
}

}  // namespace cp::pipeline
