#include "pipeline/receptacle_slots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace cp::pipeline {

namespace {

// The disc lies inside when its centre and 16 points of its rim do (a
// receptacle's corners are far coarser than 1/16 of a turn).
bool discInside(const Receptacle& r, const Vec2& c, double radius) {
  if (!r.contains(c)) return false;
  for (int k = 0; k < 16; ++k) {
    const double a = k * kPi / 8.0;
    if (!r.contains(c + radius * Vec2(std::cos(a), std::sin(a)))) return false;
  }
  return true;
}

}  // namespace

std::vector<Vec2> receptacleSlots(const Receptacle& receptacle, double radius, double gap) {
  std::vector<Vec2> slots;
  if (receptacle.polygon.empty() || !(radius > 0.0)) return slots;
  Vec2 lo = receptacle.polygon.front(), hi = lo;
  for (const Vec2& p : receptacle.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double pitch = 2.0 * radius + std::max(0.0, gap);
  // The grid centred in the bounding box, so a square receptacle's slots
  // sit symmetrically.
  const int nx = std::max(1, static_cast<int>(std::floor((hi.x() - lo.x() - 2.0 * radius) / pitch)) + 1);
  const int ny = std::max(1, static_cast<int>(std::floor((hi.y() - lo.y() - 2.0 * radius) / pitch)) + 1);
  const Vec2 first(0.5 * (lo.x() + hi.x()) - 0.5 * (nx - 1) * pitch, 0.5 * (lo.y() + hi.y()) - 0.5 * (ny - 1) * pitch);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = first + Vec2(i * pitch, j * pitch);
      if (discInside(receptacle, c, radius)) slots.push_back(c);
    }
  return slots;
}

std::optional<int> deepestFreeSlot(const std::vector<Vec2>& slots, const std::vector<bool>& taken,
                                   const Vec2& room_centre) {
  std::optional<int> best;
  double far = -1.0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (i < taken.size() && taken[i]) continue;
    const double d = (slots[i] - room_centre).norm();
    if (d > far + 1e-9) {
      far = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace cp::pipeline
