#include "sim/object_movability.hpp"

#include "sim/support_points.hpp"

namespace cp::sim {

double easiestSlidingForce(const ObjectSpec& spec, const WorldParams& world) {
  // The same per-point Coulomb limits World::buildObject gives its friction
  // joints (along the easy axis: ratio x limit; across it the full limit).
  const FrictionModel& f = spec.friction;
  const double weight = spec.mass * world.gravity;
  double force = 0.0;
  for (const auto& [p, share] : computeSupportPoints(spec, world.max_support_points).points) {
    double scale = 1.0;
    for (const FrictionPatch& patch : f.patches)
      if ((p - patch.centre).norm() <= patch.radius) scale *= patch.scale;
    force += f.coefficient * world.floor_friction_scale * scale * share * weight;
  }
  return force * f.easy_axis_ratio;
}

bool robotCanSlide(const ObjectSpec& spec, const WorldParams& world) {
  return easiestSlidingForce(spec, world) <= world.max_drive_force;
}

}  // namespace cp::sim
