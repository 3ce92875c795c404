#include "pipeline/sim_scene.hpp"

#include <string>

#include "core/errors.hpp"
#include "planning/map_io.hpp"
#include "robot_io/sim_driver.hpp"
#include "sim/random_objects.hpp"

namespace cp::pipeline {

sim::RenderScene renderSceneOf(const perception::TagLayout& tags) {
  sim::RenderScene rs;
  rs.family = tags.family;
  rs.robot_tag = {tags.robot.id, tags.robot.size, tags.robot.height, tags.robot.yaw_offset, tags.robot.offset};
  rs.object_tag = {tags.object.id, tags.object.size, tags.object.height, tags.object.yaw_offset, tags.object.offset};
  // The overhead view draws the floor's anchors; wall anchors are for a camera on the robot.
  for (const auto& a : tags.anchors)
    if (a.mount == perception::AnchorTag::Mount::Floor) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
  return rs;
}

sim::OnboardScene onboardSceneOf(const perception::TagLayout& tags, double obstacle_height) {
  sim::OnboardScene os;
  os.family = tags.family;
  os.object_tags = tags.object_faces;
  for (const auto& a : tags.anchors) os.world_tags.push_back({a.id, a.size, a.pose()});
  os.object_top_tag = renderSceneOf(tags).object_tag;
  os.obstacle_height = obstacle_height;
  return os;
}

Pose2 bodyOriginFor(const sim::ObjectSpec& spec, const Pose2& centre_pose) {
  const Vec2 origin = centre_pose.position() - Pose2{0, 0, centre_pose.yaw}.rotateToWorld(spec.bounding_centre);
  return {origin.x(), origin.y(), centre_pose.yaw};
}

void addSceneMovers(const Scene& scene, sim::World& world) {
  for (std::size_t i = 0; i < scene.sim.movers.size(); ++i) {
    try {
      world.addMover(scene.sim.movers[i]);
    } catch (const InputError& e) {
      throw InputError(scene.file.string() + ": sim.movers[" + std::to_string(i) + "]: " + e.what());
    }
  }
}

std::unique_ptr<SimulatedRoom> makeSimulatedRoom(const Scene& scene, bool with_camera) {
  auto room = std::make_unique<SimulatedRoom>();
  room->map = planning::loadMap(scene.map);
  if (scene.sim.object == "random") {
    // The object file is not read: the one object is drawn in this world.
    room->objects = sim::drawRandomObjects(1, scene.sim.object_seed, scene.sim.world).objects;
    room->object = &room->objects.front();
  } else {
    room->objects = sim::loadObjectSet(scene.sim.objects);
    room->object = &sim::findObject(room->objects, scene.sim.object);
  }
  room->world = std::make_unique<sim::World>(scene.sim.world, *room->object, &room->map, scene.sim.robot_start,
                                             bodyOriginFor(*room->object, scene.sim.object_start), scene.sim.seed);
  addSceneMovers(scene, *room->world);
  if (with_camera && scene.onboardCamera()) {
    const CameraSection& c = *scene.onboardCamera();
    room->onboard = std::make_unique<sim::OnboardRenderer>(loadCameraIntrinsics(c.intrinsics), c.robotToOptical(),
                                                           onboardSceneOf(scene.tags, scene.sim.obstacle_height),
                                                           scene.sim.render);
  }
  if (with_camera) {
    // One renderer per fixed camera, each at the pose its mount gives it
    // (CameraSection::simulatedPose): a wall camera is ray-traced obliquely
    // as the overhead one is straight down.
    for (const CameraSection* c : scene.fixedCameras()) {
      auto r = std::make_unique<sim::OverheadRenderer>(loadCameraIntrinsics(c->intrinsics), c->simulatedPose(),
                                                       renderSceneOf(scene.tags), scene.sim.render);
      r->setMap(&room->map);
      if (!room->renderer) room->renderer = std::move(r);
      else room->more_renderers.push_back(std::move(r));
    }
  }
  return room;
}

std::vector<sim::OverheadRenderer*> SimulatedRoom::fixedRenderers() const {
  std::vector<sim::OverheadRenderer*> all;
  if (renderer) all.push_back(renderer.get());
  for (const auto& r : more_renderers) all.push_back(r.get());
  return all;
}

std::unique_ptr<robot_io::Driver> worldDriver(sim::World& world) {
  return robot_io::makeCallbackDriver(
      [&world](const Twist2& cmd) { world.setCommand(cmd); },
      [&world]() -> std::optional<robot_io::Odometry> {
        const auto o = world.odometry();
        return robot_io::Odometry{o[0], o[1], o[2], o[3], o[4], o[5], static_cast<long>(o[6]), world.time()};
      },
      [&world] { return world.bumper(); },
      [&world] { return robot_io::RangeScan{world.rangeReadings(), world.time()}; });
}

}  // namespace cp::pipeline
