#pragma once
// The simulated room of a scene: the Box2D world with the scene's object
// and start poses, and a renderer for each of its cameras. Shared by `sim`,
// `demo`, `sim-server` and the benchmarks, so they all simulate one room.
#include <memory>
#include <vector>

#include "core/occupancy_grid.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/driver.hpp"
#include "sim/object_set.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

/// The tags the renderer draws, from the scene's tag layout.
sim::RenderScene renderSceneOf(const perception::TagLayout& tags);

/// What the camera on the robot sees, from the scene's tag layout: the
/// object's face tags and its top tag, every anchor (floor and wall), the
/// map's obstacles as walls of sim.obstacle_height.
sim::OnboardScene onboardSceneOf(const perception::TagLayout& tags, double obstacle_height);

/// The world body origin that puts the object's bounding-circle centre at `centre_pose`.
Pose2 bodyOriginFor(const sim::ObjectSpec& spec, const Pose2& centre_pose);

struct SimulatedRoom {
  OccupancyGrid map;
  std::vector<sim::ObjectSpec> objects;
  const sim::ObjectSpec* object = nullptr;
  std::unique_ptr<sim::World> world;
  /// The scene's first fixed camera (overhead or wall); null unless asked
  /// for and in the scene.
  std::unique_ptr<sim::OverheadRenderer> renderer;
  /// Its other fixed cameras (a wall camera, a second overhead one), in the
  /// scene's order after the first.
  std::vector<std::unique_ptr<sim::OverheadRenderer>> more_renderers;
  std::unique_ptr<sim::OnboardRenderer> onboard;    ///< the camera on the robot; likewise

  /// Every fixed camera's renderer in the scene's order (`renderer` first),
  /// as SimStateSource takes them.
  std::vector<sim::OverheadRenderer*> fixedRenderers() const;
};

/// Puts the scene's sim.movers into `world` (every mode that builds a world
/// from a scene). Throws cp::InputError naming the scene file and the mover
/// when one cannot stand where it starts (on the robot or the object).
void addSceneMovers(const Scene& scene, sim::World& world);

/// Loads the scene's map and object set and builds its world (with its movers) (and, when
/// `with_camera`, a renderer for each of the scene's cameras).
std::unique_ptr<SimulatedRoom> makeSimulatedRoom(const Scene& scene, bool with_camera);

/// A driver whose commands move `world`'s robot and whose odometry, bumper
/// and distance sensors are the world's (stamped with the world's time).
std::unique_ptr<robot_io::Driver> worldDriver(sim::World& world);

}  // namespace cp::pipeline
