#include "pipeline/tidy_staging_leg.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.hpp"
#include "core/geometry.hpp"
#include "pipeline/tidy_drive.hpp"

namespace cp::pipeline {

namespace {

bool inside(const planning::ClearanceField& field, const Vec2& p) {
  int cx = 0, cy = 0;
  field.grid().worldToCell(p, cx, cy);
  return field.grid().inBounds(cx, cy);
}

constexpr double kSample = 0.05;  // m between the leg's waypoints (the planner's resample spacing)

}  // namespace

bool robotFitsBehind(const planning::ClearanceField& field, const Vec2& at, const Vec2& ahead, double r_o,
                     double r_r, double room) {
  for (const Vec2& s : stagingPoints(at, ahead, r_o, r_r))
    if (inside(field, s) && field.clearance(s) >= r_r + room) return true;
  return false;
}

std::optional<planning::PlanResult> stagingLeg(const planning::ClearanceField& field, const Vec2& at,
                                               const Vec2& ahead, double r_o, double r_r, double need,
                                               const StagingLegParams& p) {
  const Vec2 u = (ahead - at).normalized();
  const double c0 = field.clearance(at);
  const Vec2 away = field.gradient(at);
  const int n_least = static_cast<int>(std::ceil(p.length / kSample));
  const int n_most = std::max(n_least, static_cast<int>(std::ceil(p.most / kSample)));
  for (int k = 0; k * p.step <= kPi; ++k)
    for (const double side : {1.0, -1.0}) {
      if (k == 0 && side < 0.0) continue;
      const Vec2 d = Pose2{0.0, 0.0, side * k * p.step}.rotateToWorld(u);
      // Leaning away from the nearest obstacle: a leg along the face the
      // box lies by rubs it (a box 0.28 m from the divider's end, pushed
      // parallel to the end's face, made no progress).
      if (d.dot(away) < std::sin(p.least_lean)) continue;
      // Only straight behind: the skill pushes the leg's line from there.
      bool fits = false;
      for (const double gap : {0.15, 0.08, 0.03}) {
        const Vec2 s = at - (r_o + r_r + gap) * d;
        fits = fits || (inside(field, s) && field.clearance(s) >= r_r + p.robot_room);
      }
      if (!fits) continue;
      // Along d, never closer to anything than it lies now, to the first
      // point at least `length` out that has the room: a box flush along a
      // face leaves it at a shallow angle (the robot fits behind it only
      // there), which gains the room over a longer leg.
      std::vector<Vec2> pts{at};
      int end = -1;
      for (int j = 1; j <= n_most; ++j) {
        const Vec2 q = at + (kSample * j) * d;
        if (!inside(field, q) || field.clearance(q) < std::min(c0, need) - 1e-3) break;
        pts.push_back(q);
        if (j >= n_least && field.clearance(q) >= need + p.gained) {
          end = j;
          break;
        }
      }
      if (end < 0) continue;
      planning::PlanResult leg;
      leg.path = Path(pts);
      // The corridor must hold the disc: where the object lies closer than
      // that, its true reach is the static watch's to judge.
      for (const Vec2& q : leg.path.points()) leg.clearance.push_back(std::max(need, field.clearance(q)));
      leg.min_clearance = *std::min_element(leg.clearance.begin(), leg.clearance.end());
      leg.planned_clearance = leg.min_clearance;
      leg.reference_length = leg.path.length();
      leg.object_radius = r_o;
      leg.algorithm = leg.source = "staging leg";
      return leg;
    }
  return std::nullopt;
}

}  // namespace cp::pipeline
