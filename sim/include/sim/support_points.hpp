#pragma once
// Where an object rests on the floor: a grid of support points over its
// footprint, each with its share of the weight. On a flat floor the centre of
// pressure must be the centre of mass, so the shares follow a linear pressure
// field fitted to put their centroid exactly at ObjectSpec::com_offset
// (clipped at zero where the fit would pull on the floor).
#include <utility>
#include <vector>

#include "sim/object_set.hpp"

namespace cp::sim {

struct SupportDistribution {
  std::vector<std::pair<Vec2, double>> points;  ///< body frame, weight share (sums to 1)
  /// Polar moment of the same distribution about the centre of mass, per kg
  /// (m^2): the object's inertia is mass x this.
  double inertia_per_kg_about_com = 0.0;
};

/// Grid spacing starts at spec.friction.support_spacing and grows until at
/// most `max_points` points remain (at least 3 are kept by refining for tiny
/// objects). Deterministic.
SupportDistribution computeSupportPoints(const ObjectSpec& spec, int max_points);

}  // namespace cp::sim
