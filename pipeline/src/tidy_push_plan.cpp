#include "pipeline/tidy_push_plan.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <exception>

#include "core/errors.hpp"
#include "pipeline/push_legs.hpp"
#include "pipeline/tidy_staging_leg.hpp"
#include "pipeline/tidy_obstacles.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

namespace {
// Legs per object: a way round the divider has two or three turns; more
// means the object goes round in circles.
constexpr int kMostLegs = 8;
}  // namespace

planning::PlanResult planKeepingOff(planning::Planner& planner, planning::Planner& wider, const Vec2& at,
                                    const Vec2& goal, double radius, const KeepOff& keep) {
  planning::PlanResult plain = planner.plan(at, goal, radius);  // throws when not even the bare disc fits
  if (keep.extra <= 0.0 || plain.clearance.size() != plain.path.size()) return plain;
  // The stretch between the first and the last waypoint of the bare disc's
  // path that has room on the wider map: an object lying close to a wall
  // (or a goal close to one) leaves and arrives as the bare path does.
  const planning::ClearanceField& field = planner.clearanceField();
  const double need = radius + planner.params().collision_margin;
  std::size_t a = 0, b = plain.path.size();
  for (std::size_t k = 0; k < plain.path.size(); ++k)
    if (wider.clearanceField().clearance(plain.path[k]) >= need) {
      if (b == plain.path.size()) a = k;
      b = k;
    }
  if (b == plain.path.size() || plain.path.arcLength(b) - plain.path.arcLength(a) < keep.min_stretch) return plain;
  planning::PlanResult wide;
  try {
    wide = wider.plan(plain.path[a], plain.path[b], radius);
  } catch (const std::exception&) {
    return plain;  // somewhere between, the wider disc does not fit
  }
  std::vector<Vec2> pts(plain.path.points().begin(), plain.path.points().begin() + static_cast<std::ptrdiff_t>(a));
  pts.insert(pts.end(), wide.path.points().begin(), wide.path.points().end());
  pts.insert(pts.end(), plain.path.points().begin() + static_cast<std::ptrdiff_t>(b + 1), plain.path.points().end());
  planning::PlanResult out = plain;
  out.path = Path(pts);
  if (out.path.length() > keep.most_longer * plain.path.length()) return plain;
  out.clearance.resize(out.path.size());
  for (std::size_t k = 0; k < out.path.size(); ++k) out.clearance[k] = field.clearance(out.path[k]);
  out.min_clearance = *std::min_element(out.clearance.begin(), out.clearance.end());
  out.planning_time_s += wide.planning_time_s;
  spdlog::debug("tidy: planned {:.2f} m keeping {:.2f} m more off from {:.2f} to {:.2f} m (bare disc {:.2f} m)",
                out.path.length(), keep.extra, plain.path.arcLength(a), plain.path.arcLength(b), plain.path.length());
  return out;
}

std::vector<MovingObstacle> otherObjects(TidyContext& c, int i) {
  std::vector<MovingObstacle> others;
  for (int j = 0; j < c.world.objectCount(); ++j)
    if (j != i && !c.world.objectRemoved(j)) {
      MovingObstacle m;
      m.id = j;
      m.position = c.sensing.sensed(j);
      m.radius = c.world.objectRadius(j);
      others.push_back(m);
    }
  return others;
}

std::shared_ptr<OccupancyGrid> mapAmongOthers(const TidyContext& c, const std::vector<MovingObstacle>& others, int i,
                                              const Vec2& at) {
  const double clearance = 2.0 * c.scene.planner.collision_margin;
  return std::make_shared<OccupancyGrid>(mapWithObjects(c.room.map, others, at,
                                                        c.room.objects[static_cast<std::size_t>(i)].radius(),
                                                        c.opts.obstacle_margin, clearance));
}

TidyPushPlan planPush(const TidyContext& c, const OccupancyGrid& blocked, int i, const Vec2& at, const Vec2& goal,
                      bool whole) {
  const TidyObject& obj = c.room.objects[static_cast<std::size_t>(i)];
  const double radius = obj.radius(), r_r = c.scene.robot_radius;
  const bool more_legs = !whole && c.book.legs(i) < kMostLegs;
  TidyPushPlan p;
  p.target = goal;
  planning::Planner planner(blocked, c.scene.planner);
  const KeepOff keep;
  planning::Planner wider(withStaticGrown(blocked, c.room.map, keep.extra), c.scene.planner);
  const planning::ClearanceField& field = planner.clearanceField();
  const double need = radius + c.scene.planner.collision_margin;
  std::optional<planning::PlanResult> staged;
  planning::PlanResult path;
  try {
    path = planKeepingOff(planner, wider, at, goal, radius, keep);
  } catch (const InputError&) {
    // Closer to something than a path may start: a staging leg out, if any.
    const double c0 = field.clearance(at);
    if (!more_legs || c0 <= 0.0 || c0 >= need) throw;
    staged = stagingLeg(field, at, goal, radius, r_r, need, StagingLegParams{});
    if (!staged) throw;
  }
  if (!staged && more_legs && path.path.size() >= 2) {
    // The point the robot's staging aims along (as driveToObject takes it).
    Vec2 ahead = path.path.back();
    for (std::size_t k = 1; k < path.path.size(); ++k)
      if (path.path.arcLength(k) >= 0.3) {
        ahead = path.path[k];
        break;
      }
    if (!robotFitsBehind(field, at, ahead, radius, r_r, 0.0))
      staged = stagingLeg(field, at, ahead, radius, r_r, need, StagingLegParams{});
  }
  if (staged) {
    spdlog::info("tidy: the robot cannot stand behind {} for its push: a staging leg of {:.2f} m first", obj.name,
                 staged->path.length());
    p.target = staged->path.back();
    p.plan = planInfoOnMap(blocked, std::move(*staged), p.target, r_r, radius, c.scene.corridor);
    return p;
  }
  const std::optional<std::size_t> leg = more_legs ? firstLegEnd(path.path, LegParams{}) : std::nullopt;
  if (leg) {
    p.target = path.path[*leg];
    path = planUpTo(path, *leg);
  }
  p.plan = planInfoOnMap(blocked, std::move(path), p.target, r_r, radius, c.scene.corridor);
  return p;
}

}  // namespace cp::pipeline
