#pragma once
// A room to tidy, whatever made it (a scene's `objects:`, the Box-Delivery
// benchmark's generator): the map, where the robot starts, every object
// with its start and goal, and the receptacle; and the simulated world
// holding it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/occupancy_grid.hpp"
#include "pipeline/room_objects.hpp"
#include "pipeline/scene.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

struct TidyObject {
  std::string name;
  int tag = 0;
  sim::ObjectSpec spec;      ///< finalized (bounding circle known)
  Pose2 start;               ///< bounding-circle centre and yaw
  std::optional<Vec2> goal;  ///< nullopt: the receptacle
  double radius() const { return spec.bounding_radius; }
};

struct TidyRoom {
  OccupancyGrid map;
  std::string map_name;  ///< for the log and summary.json
  Pose2 robot_start;
  std::vector<TidyObject> objects;
  std::optional<Receptacle> receptacle;
};

/// The room of a scene with `objects:` (each needs `start:`; its simulated
/// object is its `object:` or the scene's sim.object from sim.objects).
/// InputError naming the scene file and the key.
TidyRoom tidyRoomOfScene(const Scene& scene);

/// The simulated world of `room`: object i of the room is the world's
/// object i. Its walls are `map` when given (a copy of the room's that
/// outlives the room, as sim-server's), else the room's: whichever it is
/// must outlive the world.
std::unique_ptr<sim::World> makeTidyWorld(const TidyRoom& room, const sim::WorldParams& params, std::uint64_t seed,
                                          const OccupancyGrid* map = nullptr);

}  // namespace cp::pipeline
