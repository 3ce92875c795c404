#pragma once
// What happens to a path after OMPL: resampling, its clearance profile, and
// getting a start that sits too close to an obstacle back into free space.
#include <vector>

#include "core/path.hpp"
#include "planning/clearance_field.hpp"
#include "planning/grid_search.hpp"

namespace cp::planning {

/// The polyline as a cp::Path with a point every `spacing` metres (> 0), the
/// ends kept exactly. Resampled points lie on the original segments, so the
/// path's clearance does not change.
cp::Path resamplePath(const std::vector<cp::Vec2>& points, double spacing);

/// Pulls the path taut within its homotopy class without ever bringing it
/// closer than `min_clearance` to an obstacle: the polyline is subdivided
/// every `spacing` metres and points are dropped greedily wherever the segment
/// that skips them keeps the clearance, `passes` times. OMPL's randomised
/// shortcutting leaves a few per cent of length; this removes most of it.
std::vector<cp::Vec2> tightenPath(const ClearanceField& field, const std::vector<cp::Vec2>& points,
                                  double min_clearance, double spacing, int passes);

/// Clearance (metres to the nearest obstacle) at every waypoint.
std::vector<double> clearanceProfile(const ClearanceField& field, const cp::Path& path);

/// Points from `from` along the clearance gradient, in steps of a quarter
/// cell, until clearance >= min_clearance; the last point is the escaped
/// start. Empty when `from` already has that clearance; std::nullopt-like
/// failure (empty vector and `ok` false) when max_distance is not enough or
/// the gradient vanishes.
std::vector<cp::Vec2> escapeAlongGradient(const ClearanceField& field, const cp::Vec2& from,
                                          double min_clearance, double max_distance, bool& ok);

}  // namespace cp::planning
