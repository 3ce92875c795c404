#pragma once
// How both renderers draw the movers (sim/mover.hpp): a person seen from
// above is shoulders (an elliptic prism, wide across the way it walks) with
// a darker head (a narrower, taller cylinder); a second robot is a grey
// disc. Neither carries a tag.
#include <vector>

#include "ray_render.hpp"
#include "sim/mover.hpp"

namespace cp::sim::render {

/// m and BGR: a person's shoulders are at 1.45 m, the top of the head at
/// 1.70 m (an adult); a Robotino-like second robot is 0.35 m high.
struct MoverLook {
  double shoulder_height = 1.45;
  double head_height = 1.70;
  double head_radius_share = 0.42;      ///< head radius / mover radius
  double shoulder_depth_share = 0.55;   ///< front-to-back half-depth / mover radius
  double robot_height = 0.35;
  Colour clothes{140.0f, 95.0f, 60.0f};  ///< a blue shirt
  Colour hair{35.0f, 40.0f, 50.0f};
};

struct MoverSolid {
  bool person = true;
  Prism shoulders;    ///< person only
  Cylinder top;       ///< person: the head; robot: the disc
  Colour body_colour{0, 0, 0}, top_colour{0, 0, 0};
  Vec2 centre = Vec2::Zero();  ///< bounding circle, for culling
  double radius = 0.0;
};

/// The movers' solids; no solid reaches above max_height (a camera hung
/// lower than a person's head sees their top at that height).
std::vector<MoverSolid> placeMoverSolids(const std::vector<MoverState>& movers, const Colour& robot_colour,
                                         double max_height, const MoverLook& look = {});

/// The first mover surface along o + s d (s > 0): its hit, its colour and
/// which part it is (2 x mover index + 0 body / 1 head or disc); none: s = inf.
RayHit intersectMovers(const std::vector<MoverSolid>& solids, const Vec3& o, const Vec3& d, Colour& colour,
                       int& part);

}  // namespace cp::sim::render
