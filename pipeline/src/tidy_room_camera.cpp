#include "pipeline/tidy_room_camera.hpp"

#include "core/camera_info.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"

namespace cp::pipeline {

const CameraSection& roomOverheadCamera(const Scene& scene, const std::string& who) {
  const CameraSection* c = scene.overheadCamera();
  if (c == nullptr)
    throw InputError(who + ": tidy looks at the room through an overhead camera, and " + scene.file.string() +
                     " has none (camera: mount: overhead)");
  return *c;
}

OverheadCameraSpec roomCameraSpec(const CameraSection& c) {
  OverheadCameraSpec s;
  s.intrinsics = loadCameraIntrinsics(c.intrinsics);
  if (c.floor) s.floor = perception::loadFloorCalibration(*c.floor);
  if (c.floor_from_sim) s.floor = perception::FloorCalibration{c.simulatedPose(), 0.0, {}};
  return s;
}

std::vector<perception::RoomTagSpec> roomTagSpecs(const TidyRoom& room) {
  std::vector<perception::RoomTagSpec> specs;
  for (const TidyObject& o : room.objects) specs.push_back({o.tag, o.spec.height, o.radius()});
  return specs;
}

std::unique_ptr<VisionTracker> pushedObjectTracker(const Scene& scene, const TidyRoom& room, int pushed,
                                                   const OverheadCameraSpec& camera, const RoomSighting& sighting) {
  const TidyObject& o = room.objects.at(static_cast<std::size_t>(pushed));
  perception::TagLayout layout = scene.tags;
  layout.object.id = o.tag;
  layout.object.height = o.spec.height;
  VisionParams vp;
  vp.perception = scene.perception;
  vp.robot_radius = scene.robot_radius;
  vp.configured_object_radius = o.radius();
  OverheadCameraSpec spec = camera;
  if (!spec.floor && sighting.floorKnown()) spec.floor = sighting.floor();
  return std::make_unique<VisionTracker>(layout, vp, spec, std::nullopt);
}

}  // namespace cp::pipeline
