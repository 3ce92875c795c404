#include "planning/planner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "ompl_setup.hpp"
#include "planning/grid_search.hpp"
#include "planning/path_postprocess.hpp"
#include "planning/planner_config.hpp"

namespace cp::planning {

namespace {

std::string fmtPoint(const cp::Vec2& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

/// The object's radius of a plan or replan call: > 0 and finite.
void requireIn(const std::string& name, double v, double lo, bool lo_open) {
  if (!std::isfinite(v) || (lo_open ? !(v > lo) : !(v >= lo)))
    throw InputError("planner." + name + " must be " + (lo_open ? "> " : ">= ") + std::to_string(lo) +
                     " (got " + std::to_string(v) + ")");
}

/// The start or goal must lie in the map with the object disc clear.
void requireFree(const ClearanceField& field, const std::string& what, const cp::Vec2& p, double radius,
                 double min_clearance) {
  if (!isFinite(p)) throw InputError(what + " is not finite");
  int cx = 0, cy = 0;
  field.grid().worldToCell(p, cx, cy);
  if (!field.grid().inBounds(cx, cy)) throw InputError(what + " " + fmtPoint(p) + " is outside the map");
  const double c = field.clearance(p);
  if (c < min_clearance) {
    std::ostringstream s;
    s.precision(3);
    s << what << " " << fmtPoint(p) << " is "
      << (c <= 0 ? "inside an obstacle" : "too close to an obstacle") << ": clearance " << c
      << " m, the object (radius " << radius << " m) needs " << min_clearance << " m";
    throw InputError(s.str());
  }
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void PlannerParams::validate() const {
  // Each number's range and the algorithm's names: the declarations of
  // planner_config.cpp, which reading a scene checks too.
  checkDeclared(*this, plannerParamDecls(), "planner");
}

Planner::Planner(const cp::OccupancyGrid& grid, const PlannerParams& params) : params_(params) {
  params_.validate();
  field_ = ClearanceField(grid);
}

void Planner::setMap(const cp::OccupancyGrid& grid) { field_ = ClearanceField(grid); }

PlanResult Planner::plan(const cp::Vec2& start, const cp::Vec2& goal, double object_radius) {
  requireIn("object_radius", object_radius, 0.0, true);
  const double need = object_radius + params_.collision_margin;
  requireFree(field_, "start", start, object_radius, need);
  requireFree(field_, "goal", goal, object_radius, need);
  PlanResult r = solve(start, goal, object_radius, params_.time_limit, {});
  has_goal_ = true;
  last_goal_ = goal;
  last_radius_ = object_radius;
  return r;
}

PlanResult Planner::replan(const cp::Vec2& from) {
  if (!has_goal_) throw InputError("replan: nothing was planned before (call plan() first)");
  return replan(from, last_goal_, last_radius_);
}

PlanResult Planner::replan(const cp::Vec2& from, const cp::Vec2& goal, double object_radius) {
  requireIn("object_radius", object_radius, 0.0, true);
  const double need = object_radius + params_.collision_margin;
  requireFree(field_, "goal", goal, object_radius, need);
  if (!isFinite(from)) throw InputError("replan: start is not finite");
  bool escaped = true;
  std::vector<cp::Vec2> prefix = escapeAlongGradient(field_, from, need, params_.max_escape_distance, escaped);
  if (!escaped) requireFree(field_, "replan start", from, object_radius, need);  // throws with the reason
  const cp::Vec2 start = prefix.empty() ? from : prefix.back();
  if (!prefix.empty()) {
    prefix.pop_back();
    prefix.insert(prefix.begin(), from);
  }
  requireFree(field_, "replan start", start, object_radius, need);
  PlanResult r = solve(start, goal, object_radius, params_.replan_time_limit, prefix);
  has_goal_ = true;
  last_goal_ = goal;
  last_radius_ = object_radius;
  return r;
}

PlanResult Planner::solve(const cp::Vec2& start, const cp::Vec2& goal, double object_radius, double time_limit,
                          const std::vector<cp::Vec2>& prefix) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c_floor = object_radius + params_.collision_margin;
  const double res = field_.grid().resolution;
  const std::string query = "from " + fmtPoint(start) + " to goal " + fmtPoint(goal) + " for an object of radius " +
                            std::to_string(object_radius) + " m";

  // Stage 1: reachability and the clearance to ask for.
  const std::size_t cells = field_.grid().cells.size();
  const int stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(
                                     static_cast<double>(cells) / std::max(1, params_.grid_search_cells)))));
  const GridSearch lattice(field_, stride);
  const std::optional<GridPath> reference = lattice.shortest(start, goal, c_floor);
  if (!reference) {
    // The lattice can miss a gap a continuous path fits through by under a
    // block: only a miss at a relaxed threshold is a proof.
    if (!lattice.shortest(start, goal, c_floor - (0.5 * stride + 0.25) * res)) throw Unreachable("no path " + query);
  }
  // A lattice path counts when every segment of it keeps the clearance in the
  // continuous field, to within half a block (the zigzag between block
  // centres cuts corners by about that much): then a path at c_plan is known
  // to exist up to that tolerance, and the lattice path itself is the fallback.
  const double tolerance = stride > 1 ? 0.5 * stride * res : 0.0;
  const auto validAt = [&](const GridPath& p, double c) {
    for (std::size_t i = 1; i < p.points.size(); ++i)
      if (!field_.segmentClear(p.points[i - 1], p.points[i], c)) return false;
    return true;
  };
  double c_plan = c_floor;
  std::optional<GridPath> fallback;
  if (reference && validAt(*reference, c_floor)) fallback = reference;
  if (reference) {
    double hi = std::min(field_.clearance(start), field_.clearance(goal));
    if (params_.max_width > 0.0) hi = std::min(hi, 0.5 * params_.max_width);
    const double budget = (1.0 + params_.length_slack) * reference->length;
    const auto acceptable = [&](double c) {
      std::optional<GridPath> p = lattice.shortest(start, goal, c);
      if (!p || p->length > budget || !validAt(*p, std::max(c_floor, c - tolerance))) return false;
      fallback = std::move(p);
      return true;
    };
    if (hi > c_floor) {
      if (acceptable(hi)) {
        c_plan = hi;
      } else {
        double lo = c_floor;
        while (hi - lo > params_.clearance_tolerance) {
          const double mid = 0.5 * (lo + hi);
          (acceptable(mid) ? lo : hi) = mid;
        }
        c_plan = lo;
      }
    }
  }
  // What the fallback really keeps (it may be up to `tolerance` below c_plan).
  double fallback_clearance = c_floor;
  if (fallback) {
    fallback_clearance = 1e300;
    for (std::size_t i = 1; i < fallback->points.size(); ++i)
      fallback_clearance =
          std::min(fallback_clearance, field_.minClearanceOnSegment(fallback->points[i - 1], fallback->points[i]));
    fallback_clearance = std::max(c_floor, std::min(fallback_clearance, c_plan));
  }
  spdlog::debug("planner: stage 1 (lattice stride {}) {:.1f} ms, c_plan {:.3f} m", stride, 1e3 * secondsSince(t0),
                c_plan);

  // Stage 2: OMPL at c_plan, with all the time; the better (shorter, both
  // keep c_plan) of its path and the lattice path, each pulled taut.
  detail::OmplQuery q;
  q.start = start;
  q.goal = goal;
  q.algorithm = params_.algorithm;
  q.seed = params_.seed;
  q.max_iterations = params_.max_iterations;
  q.clearance_weight = params_.clearance_weight;
  q.clearance_falloff = params_.clearance_falloff;
  q.min_clearance = c_plan;
  q.time_limit = std::max(0.05 * time_limit, time_limit - secondsSince(t0));
  std::optional<std::vector<cp::Vec2>> points = detail::solveWithOmpl(field_, q);
  const auto tighten = [&](std::vector<cp::Vec2> p, double c) {
    return params_.tighten_passes > 0 ? tightenPath(field_, p, c, params_.tighten_spacing, params_.tighten_passes) : p;
  };
  std::string source = "ompl";
  if (points) *points = tighten(*points, c_plan);
  if (fallback && params_.lattice_fallback) {
    std::vector<cp::Vec2> lattice_points = tighten(fallback->points, fallback_clearance);
    // The lattice path wins when OMPL found nothing, or when it is shorter
    // without giving up more than a tolerance of clearance.
    if (!points || polylineLength(lattice_points) < polylineLength(*points)) {
      c_plan = fallback_clearance;
      spdlog::debug("planner: {} the lattice path", points ? "the OMPL path is longer than" : "OMPL failed, using");
      points = std::move(lattice_points);
      source = "lattice";
    }
  }
  if (!points) throw Unreachable("no path found within " + std::to_string(time_limit) + " s " + query);

  if (params_.smoothing_steps > 0) *points = detail::smoothWithOmpl(field_, *points, c_plan, params_.smoothing_steps);
  std::vector<cp::Vec2> all = prefix;
  all.insert(all.end(), points->begin(), points->end());
  PlanResult r;
  r.path = resamplePath(all, params_.resample_spacing);
  r.clearance = clearanceProfile(field_, r.path);
  r.min_clearance = r.clearance.empty() ? 0.0 : *std::min_element(r.clearance.begin(), r.clearance.end());
  r.planned_clearance = c_plan;
  r.reference_length = reference ? reference->length : 0.0;
  r.object_radius = object_radius;
  r.algorithm = params_.algorithm;
  r.source = source;
  r.planning_time_s = secondsSince(t0);
  spdlog::debug("planner: {} path {:.2f} m (grid reference {:.2f} m), clearance {:.3f} m (asked {:.3f}), {:.1f} ms",
                r.algorithm, r.path.length(), r.reference_length, r.min_clearance, c_plan,
                1e3 * r.planning_time_s);
  return r;
}

}  // namespace cp::planning
