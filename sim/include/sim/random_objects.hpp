#pragma once
// Random pushable objects from documented distributions (sim/README.md,
// "Random objects"): objects the project was never tuned on, for eval
// --objects random:N. Each object is an ordinary ObjectSpec, so a drawn set
// can be written as objects.yaml (sim/object_set_writer.hpp) and read back.
//
// Deterministic: object i of seed S depends on (S, i) only, through its own
// Rng stream (library-independent numbers), so random:N's first k objects
// are random:k's. The shapes also use the C library's sin, cos, exp and
// log: on another libm a value could land one rounding step (0.1 mm, 1e-3)
// apart; the written objects.yaml is what reruns a set exactly.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::sim {

/// The documented ranges (closed intervals) every drawn object lies in.
struct Range {
  double lo;
  double hi;
};
inline constexpr Range kRandomBoundingRadius{0.05, 0.30};  ///< m, uniform
inline constexpr Range kRandomMass{0.1, 8.0};              ///< kg, log-uniform
inline constexpr double kRandomComFraction = 0.6;         ///< most offset, share of the half-extent
inline constexpr Range kRandomFloorFriction{0.05, 0.9};    ///< uniform
inline constexpr int kRandomMaxPatches = 2;                ///< 0, 1 or 2, equally likely
inline constexpr Range kRandomPatchRadius{0.2, 0.5};       ///< share of the bounding radius, uniform
inline constexpr Range kRandomPatchScale{0.25, 8.0};       ///< log-uniform
inline constexpr double kRandomAnisotropicShare = 1.0 / 3.0;
inline constexpr Range kRandomEasyAxisRatio{0.05, 1.0};    ///< log-uniform, anisotropic objects
inline constexpr Range kRandomEasyAxisYaw{0.0, 3.14159265358979323846};  ///< rad, uniform (an axis: yaw and yaw + pi are one)
inline constexpr Range kRandomContactFriction{0.05, 0.8};  ///< uniform
inline constexpr Range kRandomHeight{0.08, 0.30};          ///< m, uniform
inline constexpr Range kRandomPolygonSides{3, 8};          ///< uniform integer
/// m: the thinnest a drawn part may be (the object format's floor is 3 cm).
inline constexpr double kRandomMinPartWidth = 0.035;
/// Most objects one draw may ask for (random:N).
inline constexpr int kMaxRandomObjects = 100000;

/// The kind of footprint drawn; the four shape classes, each a quarter of the objects.
enum class RandomShape { Circle, Box, Polygon, Union };

struct RandomObjectDraw {
  std::vector<ObjectSpec> objects;  ///< finalized, named s<seed>_<index>_<kind>
  std::vector<RandomShape> shapes;  ///< the class each object was drawn as
  /// Property draws refused by the feasibility rule (the robot's drive force
  /// cannot slide the object) and drawn again.
  int immovable_redrawn = 0;
  /// Shape draws refused (a part thinner than kRandomMinPartWidth, a polygon
  /// edge under 1 cm, the bounding radius outside its range once rounded)
  /// and drawn again.
  int shape_redrawn = 0;
};

/// Draws `count` (1..kMaxRandomObjects) objects for `seed`; the
/// feasibility rule uses `world` (max_drive_force, gravity,
/// floor_friction_scale, max_support_points). InputError for a bad count.
RandomObjectDraw drawRandomObjects(int count, std::uint64_t seed, const WorldParams& world);

/// "random:N" -> N; nullopt for any text not starting with "random:";
/// InputError naming `option` and the text when N is not an integer in
/// 1..kMaxRandomObjects.
std::optional<int> parseRandomObjectCount(const std::string& text, const std::string& option);

}  // namespace cp::sim
