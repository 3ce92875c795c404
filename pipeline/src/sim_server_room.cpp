#include "pipeline/sim_server_room.hpp"

#include <spdlog/spdlog.h>

#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_take_away.hpp"

namespace cp::pipeline {

namespace {

// A room scene (`objects:`): the world holds every object, object i of the
// scene as the world's object i (as `tidy` builds it), the overhead camera
// draws each with its own tag, and a receptacle that takes delivered objects
// away removes those resting inside it (the rule `tidy` judges by).
void serveEveryObject(const Scene& scene, sim::ServedRoom& served, bool with_camera) {
  const TidyRoom room = tidyRoomOfScene(scene);
  served.world = makeTidyWorld(room, scene.sim.world, scene.sim.seed, &served.map);
  served.after_step = takeAwayDelivered(room);
  // The first fixed camera is the one served (/overhead.jpg), as for a
  // single-object scene (makeSimulatedRoom).
  const std::vector<const CameraSection*> fixed = scene.fixedCameras();
  if (with_camera && !fixed.empty()) {
    sim::RenderScene rs = renderSceneOf(scene.tags);
    for (const TidyObject& o : room.objects) rs.room_tag_ids.push_back(o.tag);
    served.renderer = std::make_unique<sim::OverheadRenderer>(loadCameraIntrinsics(fixed.front()->intrinsics),
                                                              fixed.front()->simulatedPose(), rs, scene.sim.render);
    served.renderer->setMap(&served.map);
  }
}

}  // namespace

std::unique_ptr<sim::ServedRoom> sceneServedRoom(const std::filesystem::path& file, bool with_camera) {
  auto room = std::make_unique<sim::ServedRoom>();
  const Scene scene = loadScene(file);
  auto sim_room = makeSimulatedRoom(scene, with_camera);
  room->map = std::move(sim_room->map);
  room->has_map = true;
  if (sim_room->renderer) {
    room->renderer = std::move(sim_room->renderer);
    room->renderer->setMap(&room->map);
  }
  std::string objects;
  if (scene.objects.empty()) {
    // The world points at the room's own map (the served room outlives sim_room).
    room->world = std::make_unique<sim::World>(scene.sim.world, *sim_room->object, &room->map, scene.sim.robot_start,
                                               bodyOriginFor(*sim_room->object, scene.sim.object_start),
                                               scene.sim.seed);
    objects = "object " + sim_room->object->name;
  } else {
    room->renderer.reset();
    serveEveryObject(scene, *room, with_camera);
    objects = std::to_string(scene.objects.size()) + " objects";
  }
  // The scene's people and robots walk here too (and are drawn by its cameras).
  addSceneMovers(scene, *room->world);
  // A camera on the robot in the scene (camera.mount: onboard, or one of
  // `cameras:`): served as /cam0 and /cam0.mjpg, as a Robotino serves its own.
  room->onboard = std::move(sim_room->onboard);
  room->onboard_fps = scene.sim.onboard_fps;
  if (const CameraSection* c = scene.overheadCamera()) room->overhead_latency = c->latency;
  if (const CameraSection* c = scene.onboardCamera()) room->onboard_latency = c->latency;
  spdlog::info("sim-server: scene {} ({}, {} mover(s))", file.string(), objects, scene.sim.movers.size());
  return room;
}

}  // namespace cp::pipeline
