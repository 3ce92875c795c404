#include "pipeline/tidy_room.hpp"

#include "core/errors.hpp"
#include "pipeline/sim_scene.hpp"
#include "planning/map_io.hpp"
#include "sim/random_objects.hpp"

namespace cp::pipeline {

TidyRoom tidyRoomOfScene(const Scene& scene) {
  const std::string file = scene.file.string();
  if (scene.objects.empty()) throw InputError(file + ": objects: missing (tidy needs the room's objects)");
  TidyRoom room;
  room.map = planning::loadMap(scene.map);
  room.map_name = scene.map.string();
  room.robot_start = scene.sim.robot_start;
  room.receptacle = scene.receptacle;
  std::vector<sim::ObjectSpec> set;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const RoomObject& o = scene.objects[i];
    const std::string key = file + ": objects[" + std::to_string(i) + "]";
    if (!o.start) throw InputError(key + ".start: missing (where the simulated object starts)");
    TidyObject t;
    t.name = o.name;
    t.tag = o.tag;
    t.start = *o.start;
    t.goal = o.goal;
    const std::string what = o.sim_object.value_or(scene.sim.object);
    if (what == "random") {
      t.spec = sim::drawRandomObjects(static_cast<int>(i) + 1, scene.sim.object_seed, scene.sim.world).objects.back();
    } else {
      if (set.empty()) set = sim::loadObjectSet(scene.sim.objects);
      try {
        t.spec = sim::findObject(set, what);
      } catch (const InputError& e) {
        throw InputError(key + ".object: " + e.what());
      }
    }
    room.objects.push_back(std::move(t));
  }
  return room;
}

std::unique_ptr<sim::World> makeTidyWorld(const TidyRoom& room, const sim::WorldParams& params, std::uint64_t seed,
                                          const OccupancyGrid* map) {
  if (room.objects.empty()) throw InputError("tidy: the room holds no object");
  const TidyObject& first = room.objects.front();
  auto world = std::make_unique<sim::World>(params, first.spec, map ? map : &room.map, room.robot_start,
                                            bodyOriginFor(first.spec, first.start), seed);
  for (std::size_t i = 1; i < room.objects.size(); ++i)
    world->addObject(room.objects[i].spec, bodyOriginFor(room.objects[i].spec, room.objects[i].start));
  return world;
}

}  // namespace cp::pipeline
