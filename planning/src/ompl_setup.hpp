#pragma once
// The OMPL half of the planner (private to planning/): validity, motion
// checking and objective on the clearance field, the planner zoo, and
// OMPL's simplification.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planning/clearance_field.hpp"

namespace cp::planning::detail {

/// One OMPL solve. The planner fills every field from PlannerParams (whose
/// members are the declared defaults), so none has a default of its own.
struct OmplQuery {
  cp::Vec2 start = cp::Vec2::Zero();
  cp::Vec2 goal = cp::Vec2::Zero();
  double min_clearance = 0.0;  ///< validity: field clearance >= this
  std::string algorithm;
  double time_limit = 0.0;
  std::uint64_t max_iterations = 0;  ///< 0 = until time_limit or, for RRTConnect, the first solution
  std::uint64_t seed = 0;
  double clearance_weight = 0.0;
  double clearance_falloff = 0.0;
};

/// True for the names makePlanner() knows.
bool knownAlgorithm(const std::string& name);
/// "rrtconnect, rrtstar, ..." for messages.
std::string knownAlgorithms();
/// The same names, for planner.algorithm's declaration.
std::vector<std::string> algorithmNames();

/// Solves, then removes redundant vertices and shortcuts (OMPL's
/// PathSimplifier, fixed step counts: deterministic for a seed); the
/// waypoints (start and goal exact) or nullopt when OMPL found no exact
/// solution within the time limit.
std::optional<std::vector<cp::Vec2>> solveWithOmpl(const ClearanceField& field, const OmplQuery& query);

/// OMPL's B-spline smoothing of a polyline, `steps` rounds, each change kept
/// only where the path keeps `min_clearance` (deterministic).
std::vector<cp::Vec2> smoothWithOmpl(const ClearanceField& field, const std::vector<cp::Vec2>& points,
                                     double min_clearance, unsigned steps);

}  // namespace cp::planning::detail
