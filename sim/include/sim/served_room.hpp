#pragma once
// The room `corridor_push sim-server` serves: the world stepped behind the
// Robotino REST paths, its map and its cameras, kept together so that the
// world's pointer to the map and the renderers stay valid while it is served
// (a ServedRoom is held by pointer and never moved once built).
#include <functional>
#include <memory>

#include "core/occupancy_grid.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::sim {

/// Everything the backend serves, kept alive for the server's lifetime.
struct ServedRoom {
  OccupancyGrid map;
  bool has_map = false;
  std::unique_ptr<World> world;
  std::unique_ptr<OverheadRenderer> renderer;  ///< the overhead camera (/overhead.jpg), if any
  std::unique_ptr<OnboardRenderer> onboard;    ///< the camera on the robot (/cam0), if any
  double onboard_fps = 10.0;
  double overhead_latency = 0.0;  ///< s, the scene cameras' `latency`: their frames are served this late
  double onboard_latency = 0.0;
  /// What the room does by itself after every step of its world (a
  /// receptacle that takes delivered objects away); empty: nothing.
  std::function<void(World&)> after_step;
};

/// No scene: an empty floor, the robot at the origin, a 0.4 m 3 kg box 0.8 m
/// ahead, no camera (`sim-server --empty`, or no scene at all).
std::unique_ptr<ServedRoom> emptyFloorRoom();

}  // namespace cp::sim
