#include "sim/served_room.hpp"

#include <spdlog/spdlog.h>

#include "sim/object_set.hpp"

namespace cp::sim {

std::unique_ptr<ServedRoom> emptyFloorRoom() {
  auto room = std::make_unique<ServedRoom>();
  ObjectSpec box;
  box.name = "default_box";
  box.description = "0.4 m box, 3 kg (sim-server default)";
  box.parts = {makeBoxPart(0.4, 0.4)};
  box.mass = 3.0;
  finalizeObjectSpec(box, "sim-server default object");
  room->world = std::make_unique<World>(WorldParams{}, box, nullptr, Pose2{0, 0, 0}, Pose2{0.8, 0, 0}, 1);
  spdlog::info("sim-server: no scene, an empty floor with a 0.4 m box at (0.8, 0)");
  return room;
}

}  // namespace cp::sim
