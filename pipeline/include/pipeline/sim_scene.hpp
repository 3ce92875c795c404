#pragma once
// The simulated room of a scene: the Box2D world with the scene's object
// and start poses, and the overhead camera rendering it. Shared by `sim`,
// `demo`, `sim-server` and the benchmarks, so they all simulate one room.
#include <memory>

#include "core/occupancy_grid.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/driver.hpp"
#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

/// The tags the renderer draws, from the scene's tag layout.
sim::RenderScene renderSceneOf(const perception::TagLayout& tags);

/// The world body origin that puts the object's bounding-circle centre at `centre_pose`.
Pose2 bodyOriginFor(const sim::ObjectSpec& spec, const Pose2& centre_pose);

struct SimulatedRoom {
  OccupancyGrid map;
  std::vector<sim::ObjectSpec> objects;
  const sim::ObjectSpec* object = nullptr;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::OverheadRenderer> renderer;  ///< null unless asked for
};

/// Loads the scene's map and object set and builds its world (and the
/// overhead camera when `with_camera`).
std::unique_ptr<SimulatedRoom> makeSimulatedRoom(const Scene& scene, bool with_camera);

/// A driver whose commands move `world`'s robot and whose odometry is the world's.
std::unique_ptr<robot_io::Driver> worldDriver(sim::World& world);

}  // namespace cp::pipeline
