#pragma once
// A room to tidy in a scene (docs/formats.md, scene.yaml `objects:` and
// `receptacle:`): several objects, each tracked by its own tag, each with a
// goal of its own or a place in the receptacle.
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/geometry.hpp"

namespace cp::pipeline {

/// One entry of `objects:`.
struct RoomObject {
  int tag = 0;                   ///< the object's tag id (unique in the scene)
  std::string name;              ///< default "object<tag>"
  std::optional<double> radius;  ///< m, bounding radius; nullopt: the simulated object's (or estimated)
  std::optional<Vec2> goal;      ///< nullopt: a place in the receptacle
  /// The simulator's: which object of the object set, and where it starts
  /// (its bounding-circle centre and yaw); nullopt: sim.object / not simulated.
  std::optional<std::string> sim_object;
  std::optional<Pose2> start;
};

/// `receptacle:`: where every object without a goal of its own goes.
struct Receptacle {
  std::vector<Vec2> polygon;  ///< counter-clockwise, >= 3 vertices (a rectangle: its four corners)
  /// The benchmark's rule: a delivered object is taken out of the room (and
  /// every object aims at the receptacle's centre); false: it stays, and
  /// each object gets a slot of its own so later ones still fit.
  bool takes_away = false;

  bool contains(const Vec2& p) const;
  Vec2 centre() const;  ///< the vertices' mean
  double area() const;
};

/// Reads `objects:` and `receptacle:` of the scene `r` (both optional).
/// InputError naming the file and the key: a tag used twice, a missing
/// tag, an object without goal when there is no receptacle, a receptacle
/// with fewer than 3 corners or no area, a rectangle with x1 <= x0.
void loadRoomObjects(const YamlReader& r, std::vector<RoomObject>& objects, std::optional<Receptacle>& receptacle);

}  // namespace cp::pipeline
