#pragma once
// Plans the object's centre from its start to the goal on a static map with
// OMPL, in R^2 (the object is a disc, so its heading does not matter).
//
// The paper's corridor width is twice the *smallest* clearance along the path,
// a bottleneck that no additive OMPL objective optimises. So planning is two
// stages:
//  1. On the clearance field's grid, find the largest clearance c_plan (up to
//     the cap) whose shortest path is at most (1 + length_slack) times the
//     shortest path the object fits through at all. This also refuses an
//     unreachable goal at once instead of sampling until the time limit.
//     A lattice path counts only when all its segments keep that clearance in
//     the continuous field (to half a lattice block), so a path at c_plan is
//     known to exist.
//  2. OMPL plans with validity "clearance >= c_plan" (object disc plus that
//     much room), with an objective of length plus a clearance cost, then the
//     path is shortcut, B-spline smoothed and pulled taut with the same
//     validity (so post-processing never narrows the corridor below c_plan).
//     The lattice path, pulled taut the same way, is the fallback and the
//     yardstick: the shorter of the two is kept, then resampled.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/occupancy_grid.hpp"
#include "core/path.hpp"
#include "planning/clearance_field.hpp"
#include "planning/errors.hpp"

namespace cp::planning {

struct PlannerParams {
  /// OMPL planner: "rrtconnect" (RRTConnect, stops at the first solution, then
  /// simplification), "rrtstar", "informedrrtstar", "prmstar", "bitstar"
  /// (optimising: they use the whole time_limit). Default from
  /// bench/planning (see the README there).
  std::string algorithm = "rrtconnect";
  /// Wall-clock budget of plan(), seconds (> 0): OMPL gets what stage 1
  /// leaves of it (at least 5 %); post-processing is deterministic and quick.
  double time_limit = 1.0;
  /// Seed of OMPL's random numbers: the same seed, map and query give the
  /// same path (see max_iterations for the optimising planners).
  std::uint64_t seed = 1;
  /// Weight of the clearance cost against length in the optimising planners'
  /// objective: cost per metre = 1 + clearance_weight * max(0, 1 - (c -
  /// c_plan) / clearance_falloff). 0 = shortest path within the validity.
  double clearance_weight = 1.0;
  /// Metres above c_plan beyond which extra clearance costs nothing.
  double clearance_falloff = 0.5;
  /// Spacing of the resampled output path, metres (> 0).
  double resample_spacing = 0.05;
  /// Cap on the corridor width the planner seeks, metres (0 = uncapped): it
  /// asks for at most max_width / 2 clearance, and takes the shortest path
  /// among those that have it.
  double max_width = 0.0;
  /// How much longer than the shortest feasible path a path may be to gain
  /// clearance (0.09 = 9 %). Stage 1 measures it on its lattice, so this
  /// stays a little below the 10 % the benchmark allows.
  double length_slack = 0.09;
  /// Extra distance kept between the object disc and obstacles, metres (>= 0).
  double collision_margin = 0.01;
  /// Iteration cap of the OMPL solve (0 = none). RRTConnect stops at its
  /// first solution, so it is deterministic for a seed anyway; RRT*,
  /// Informed RRT* and BIT* are deterministic only when this cap, not the
  /// time limit, ends their search (BIT* draws from OMPL's global generator,
  /// which is reset per solve, so it ignores `seed`); PRM* never is (OMPL
  /// grows its roadmap in a second thread).
  std::uint64_t max_iterations = 0;
  /// Keep stage 1's lattice path (pulled taut) when it is shorter than OMPL's
  /// or OMPL finds none. false = always OMPL's path (to compare planners).
  bool lattice_fallback = true;
  /// Rounds of OMPL's B-spline smoothing after shortcutting (0 = none); each
  /// change is kept only where the path keeps its clearance.
  unsigned smoothing_steps = 3;
  /// After OMPL's simplification the path is pulled taut (tightenPath) with
  /// points every tighten_spacing metres, tighten_passes times (0 = off).
  double tighten_spacing = 0.1;
  int tighten_passes = 2;
  /// Time limit of replan(), seconds (> 0): short, since it runs during a push.
  double replan_time_limit = 0.05;
  /// How far replan() may move a start that is too close to an obstacle out
  /// along the clearance gradient before planning, metres.
  double max_escape_distance = 0.5;
  /// Precision of stage 1's search for c_plan, metres.
  double clearance_tolerance = 0.02;
  /// Stage 1 searches a lattice of at most about this many blocks (a map with
  /// more cells is searched in blocks of k x k cells): the search's time is
  /// bounded on large maps at the price of up to half a block of clearance.
  int grid_search_cells = 40000;

  /// Throws cp::InputError naming the first invalid field.
  void validate() const;
};

struct PlanResult {
  cp::Path path;                  ///< resampled at resample_spacing, start and goal exact
  std::vector<double> clearance;  ///< per waypoint: metres from the path to the nearest obstacle
  double planning_time_s = 0.0;   ///< wall clock of the whole plan() / replan()
  std::string algorithm;          ///< the OMPL planner asked
  /// "ompl", or "lattice" when stage 1's lattice path (pulled taut) was
  /// shorter than OMPL's or OMPL found none: both keep planned_clearance.
  std::string source;
  double min_clearance = 0.0;     ///< smallest value of `clearance` (half the paper's w)
  double planned_clearance = 0.0; ///< c_plan: the clearance stage 1 asked OMPL for
  double reference_length = 0.0;  ///< the shortest grid path the object fits through, metres
  double object_radius = 0.0;
};

class Planner {
 public:
  /// Builds the clearance field once; throws cp::InputError on invalid params
  /// or an empty grid.
  Planner(const cp::OccupancyGrid& grid, const PlannerParams& params);

  /// Plans for a disc of `object_radius` from start to goal. Throws
  /// cp::InputError when start or goal is outside the map or the disc there
  /// overlaps an obstacle, or the radius is not > 0; planning::Unreachable
  /// when no path exists (found within the time limits).
  PlanResult plan(const cp::Vec2& start, const cp::Vec2& goal, double object_radius);

  /// Replans from the object's current position to the last goal (with the
  /// last radius), within replan_time_limit. A start that the object disc
  /// already overlaps an obstacle at (it was pushed close to one) is first
  /// moved out along the clearance gradient, and kept as the first waypoint.
  /// Throws cp::InputError when nothing was planned before.
  PlanResult replan(const cp::Vec2& from);
  /// Replans with a new goal and radius (same rules as replan(from)).
  PlanResult replan(const cp::Vec2& from, const cp::Vec2& goal, double object_radius);

  /// A changed map (an obstacle appeared): rebuilds the clearance field;
  /// the next replan() uses it.
  void setMap(const cp::OccupancyGrid& grid);

  const ClearanceField& clearanceField() const { return field_; }
  const PlannerParams& params() const { return params_; }

 private:
  PlanResult solve(const cp::Vec2& start, const cp::Vec2& goal, double object_radius, double time_limit,
                   const std::vector<cp::Vec2>& prefix);

  PlannerParams params_;
  ClearanceField field_;
  bool has_goal_ = false;
  cp::Vec2 last_goal_ = cp::Vec2::Zero();
  double last_radius_ = 0.0;
};

}  // namespace cp::planning
