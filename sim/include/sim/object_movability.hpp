#pragma once
// Whether the simulated robot can slide an object over the floor at all:
// the force the floor's friction needs to translate it, in its easiest
// direction, against the most force the robot's wheels give
// (WorldParams::max_drive_force, 250 N by default). An object that needs
// more stays put however it is pushed along a path; the random object
// generator draws such an object again (sim/README.md, "Random objects").
#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::sim {

/// N: the floor friction that a steady translation of the object along its
/// easy axis (any direction for an isotropic object) has to overcome, as the
/// world models it: the sum over the support points (computeSupportPoints
/// with `world.max_support_points`) of coefficient x floor_friction_scale x
/// patch scales x weight share x mass x gravity, times easy_axis_ratio. Any
/// other direction of translation needs at least as much. `spec` must be
/// finalized (finalizeObjectSpec).
double easiestSlidingForce(const ObjectSpec& spec, const WorldParams& world);

/// True when easiestSlidingForce(spec, world) <= world.max_drive_force.
bool robotCanSlide(const ObjectSpec& spec, const WorldParams& world);

}  // namespace cp::sim
