#include "ompl_setup.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

namespace cp::planning::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

cp::Vec2 toVec(const ob::State* s) {
  const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
  return {rv->values[0], rv->values[1]};
}

/// Valid = the object disc plus the requested room is clear of obstacles.
class ClearanceValidity : public ob::StateValidityChecker {
 public:
  ClearanceValidity(const ob::SpaceInformationPtr& si, const ClearanceField& field, double min_clearance)
      : ob::StateValidityChecker(si), field_(field), min_clearance_(min_clearance) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* s) const override { return field_.clearance(toVec(s)) >= min_clearance_; }
  double clearance(const ob::State* s) const override { return field_.clearance(toVec(s)) - min_clearance_; }

 private:
  const ClearanceField& field_;
  double min_clearance_;
};

/// Exact segment checks by marching on the distance field, instead of OMPL's
/// fixed-resolution sampling (which can step over a thin obstacle).
class ClearanceMotion : public ob::MotionValidator {
 public:
  ClearanceMotion(const ob::SpaceInformationPtr& si, const ClearanceField& field, double min_clearance)
      : ob::MotionValidator(si), field_(field), min_clearance_(min_clearance) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = field_.segmentClear(toVec(s1), toVec(s2), min_clearance_);
    if (!ok) ++invalid_;
    else ++valid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const cp::Vec2 a = toVec(s1), b = toVec(s2);
    const double length = (b - a).norm();
    const double floor_step = 0.25 * field_.grid().resolution;
    double t = 0.0, last_ok = 0.0;
    while (t <= length) {
      const double c = field_.clearance(length > 0 ? a + (b - a) * (t / length) : a);
      if (c < min_clearance_) break;
      last_ok = t;
      if (t == length) {
        ++valid_;
        return true;
      }
      t = std::min(length, t + std::max(c - min_clearance_, floor_step));
    }
    ++invalid_;
    const double fraction = length > 0 ? last_ok / length : 0.0;
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, fraction, last_valid.first);
    last_valid.second = fraction;
    return false;
  }

 private:
  const ClearanceField& field_;
  double min_clearance_;
};

/// Length plus a clearance cost: a metre near the validity boundary costs up
/// to 1 + weight, a metre `falloff` further from obstacles costs 1.
class ClearanceCostObjective : public ob::StateCostIntegralObjective {
 public:
  ClearanceCostObjective(const ob::SpaceInformationPtr& si, const ClearanceField& field, double min_clearance,
                         double weight, double falloff)
      : ob::StateCostIntegralObjective(si, false), field_(field), min_clearance_(min_clearance),
        weight_(weight), falloff_(falloff) {
    description_ = "length + clearance cost";
    setCostToGoHeuristic(&ob::goalRegionCostToGo);
  }
  ob::Cost stateCost(const ob::State* s) const override {
    const double surplus = field_.clearance(toVec(s)) - min_clearance_;
    return ob::Cost(1.0 + weight_ * std::max(0.0, 1.0 - surplus / falloff_));
  }
  // Every metre costs at least 1: the straight-line distance is admissible,
  // which the informed planners need to focus their search.
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(si_->distance(s1, s2));
  }

 private:
  const ClearanceField& field_;
  double min_clearance_, weight_, falloff_;
};

/// Uniform sampling from an RNG seeded by the query, so the seed decides the
/// samples even though OMPL's global seed can only be set once per process.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

constexpr std::array<const char*, 5> kAlgorithms = {"rrtconnect", "rrtstar", "informedrrtstar", "prmstar",
                                                    "bitstar"};

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "rrtconnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "rrtstar") return std::make_shared<og::RRTstar>(si);
  if (name == "informedrrtstar") return std::make_shared<og::InformedRRTstar>(si);
  if (name == "prmstar") return std::make_shared<og::PRMstar>(si);
  // OMPL's default BIT* uses k-nearest neighbours, which it insists on naming kBITstar.
  return std::make_shared<og::BITstar>(si, "kBITstar");
}

std::once_flag quiet_ompl;

ob::SpaceInformationPtr makeSpaceInformation(const ClearanceField& field, double min_clearance, std::uint64_t seed) {
  const cp::OccupancyGrid& grid = field.grid();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const cp::Vec2& corner : {cp::Vec2(0, 0), cp::Vec2(grid.widthMetres(), 0),
                                cp::Vec2(0, grid.heightMetres()),
                                cp::Vec2(grid.widthMetres(), grid.heightMetres())}) {
    const cp::Vec2 w = grid.origin.transformToWorld(corner);
    lo_x = std::min(lo_x, w.x()), hi_x = std::max(hi_x, w.x());
    lo_y = std::min(lo_y, w.y()), hi_y = std::max(hi_y, w.y());
  }
  bounds.setLow(0, lo_x), bounds.setHigh(0, hi_x);
  bounds.setLow(1, lo_y), bounds.setHigh(1, hi_y);
  space->setBounds(bounds);
  // Each sampler a planner allocates gets the next seed of a sequence that
  // starts at the query's seed.
  auto next_seed = std::make_shared<std::uint_fast32_t>(static_cast<std::uint_fast32_t>(seed * 7919u + 17u));
  space->setStateSamplerAllocator([next_seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, (*next_seed)++);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ClearanceValidity>(si, field, min_clearance));
  si->setMotionValidator(std::make_shared<ClearanceMotion>(si, field, min_clearance));
  si->setup();

  return si;
}


}  // namespace

bool knownAlgorithm(const std::string& name) {
  return std::find(kAlgorithms.begin(), kAlgorithms.end(), name) != kAlgorithms.end();
}

std::vector<std::string> algorithmNames() { return {kAlgorithms.begin(), kAlgorithms.end()}; }

std::string knownAlgorithms() {
  std::string s;
  for (const char* a : kAlgorithms) s += (s.empty() ? "" : ", ") + std::string(a);
  return s;
}

std::optional<std::vector<cp::Vec2>> solveWithOmpl(const ClearanceField& field, const OmplQuery& q) {
  // OMPL's informational chatter (planner set-up, tree sizes) is not ours to
  // print; its warnings and errors still show.
  // OMPL's global seed feeds the RNGs inside planners and the simplifier.
  // Setting it again restarts its sequence of seeds (OMPL complains that this
  // is not deterministic, meaning: not the seed given, but the first one), so
  // every solve starts from the same state; the samplers below carry the
  // query's own seed.
  std::call_once(quiet_ompl, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
  {
    static std::mutex seed_mutex;
    std::lock_guard<std::mutex> lock(seed_mutex);
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(1);
    ompl::msg::setLogLevel(level);
  }

  const cp::OccupancyGrid& grid = field.grid();
  const ob::SpaceInformationPtr si = makeSpaceInformation(field, q.min_clearance, q.seed);
  const ob::StateSpacePtr& space = si->getStateSpace();
  ob::ScopedState<> start(space), goal(space);
  start[0] = q.start.x(), start[1] = q.start.y();
  goal[0] = q.goal.x(), goal[1] = q.goal.y();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 0.25 * grid.resolution);
  auto objective = std::make_shared<ClearanceCostObjective>(si, field, q.min_clearance, q.clearance_weight,
                                                            q.clearance_falloff);
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = makePlanner(q.algorithm, si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(q.time_limit);
  if (q.max_iterations > 0) {
    // Planners check the condition once per iteration: counting the checks
    // makes an optimising planner's work, and so its result, independent of
    // the machine's speed.
    auto checks = std::make_shared<std::uint64_t>(0);
    const std::uint64_t limit = q.max_iterations;
    ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([checks, limit] {
                                              return ++*checks > limit;
                                            }));
  }
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;

  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  // Shortcutting and smoothing check every change with the same validity, so
  // they never bring the path closer to an obstacle than min_clearance.
  og::PathSimplifier simplifier(si, pdef->getGoal());
  simplifier.reduceVertices(path);
  simplifier.shortcutPath(path);

  std::vector<cp::Vec2> points;
  points.reserve(path.getStateCount() + 2);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) points.push_back(toVec(path.getState(i)));
  // The goal is accepted within a quarter cell: end exactly on it.
  if (points.empty() || points.front() != q.start) points.insert(points.begin(), q.start);
  if (points.back() != q.goal) {
    if ((points.back() - q.goal).norm() < 0.5 * grid.resolution && points.size() > 1) points.back() = q.goal;
    else points.push_back(q.goal);
  }
  return points;
}

std::vector<cp::Vec2> smoothWithOmpl(const ClearanceField& field, const std::vector<cp::Vec2>& points,
                                     double min_clearance, unsigned steps) {
  if (points.size() < 3 || steps == 0) return points;
  const ob::SpaceInformationPtr si = makeSpaceInformation(field, min_clearance, 1);
  og::PathGeometric path(si);
  for (const cp::Vec2& p : points) {
    ob::ScopedState<> s(si->getStateSpace());
    s[0] = p.x(), s[1] = p.y();
    path.append(s.get());
  }
  og::PathSimplifier(si).smoothBSpline(path, steps);
  std::vector<cp::Vec2> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toVec(path.getState(i)));
  out.front() = points.front();
  out.back() = points.back();
  return out;
}

}  // namespace cp::planning::detail
