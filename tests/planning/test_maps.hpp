#pragma once
// Synthetic maps with a known answer, and a reference shortest path that does
// not share code with the planner (Dijkstra on cells + line-of-sight).
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "core/occupancy_grid.hpp"
#include "planning/clearance_field.hpp"

namespace cp::planning::test_maps {

/// An empty map of w x h metres at `res`, walls one cell thick all round.
inline OccupancyGrid emptyMap(double w, double h, double res = 0.05) {
  OccupancyGrid g;
  g.width = static_cast<int>(std::lround(w / res));
  g.height = static_cast<int>(std::lround(h / res));
  g.resolution = res;
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int x = 0; x < g.width; ++x) g.cells[x] = g.cells[static_cast<std::size_t>(g.height - 1) * g.width + x] = 1;
  for (int y = 0; y < g.height; ++y) g.cells[static_cast<std::size_t>(y) * g.width] = g.cells[static_cast<std::size_t>(y) * g.width + g.width - 1] = 1;
  return g;
}

/// Fills [x0, x1) x [y0, y1) (metres, map frame) with obstacle.
inline void fillBox(OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  for (int cy = static_cast<int>(std::lround(y0 / g.resolution)); cy < std::lround(y1 / g.resolution); ++cy)
    for (int cx = static_cast<int>(std::lround(x0 / g.resolution)); cx < std::lround(x1 / g.resolution); ++cx)
      if (g.inBounds(cx, cy)) g.cells[static_cast<std::size_t>(cy) * g.width + cx] = 1;
}

/// Reference length: Dijkstra over cell centres whose clearance >= c (8
/// neighbours), then greedy line-of-sight shortcuts checked every 1/10 cell.
inline double referenceLength(const ClearanceField& f, const Vec2& start, const Vec2& goal, double c) {
  const OccupancyGrid& g = f.grid();
  int sx, sy, gx, gy;
  g.worldToCell(start, sx, sy);
  g.worldToCell(goal, gx, gy);
  const int n = g.width * g.height;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<>> q;
  dist[sy * g.width + sx] = 0;
  q.emplace(0.0, sy * g.width + sx);
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    if (u == gy * g.width + gx) break;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = u % g.width + dx, y = u / g.width + dy;
        if ((dx == 0 && dy == 0) || !g.inBounds(x, y)) continue;
        const int v = y * g.width + x;
        if (v != gy * g.width + gx && f.cellClearance(x, y) < c) continue;
        const double nd = d + std::hypot(dx, dy) * g.resolution;
        if (nd < dist[v]) dist[v] = nd, prev[v] = u, q.emplace(nd, v);
      }
  }
  if (!std::isfinite(dist[gy * g.width + gx])) return -1.0;
  std::vector<Vec2> pts{goal};
  for (int u = prev[gy * g.width + gx]; u != -1 && u != sy * g.width + sx; u = prev[u])
    pts.push_back(g.cellCentre(u % g.width, u / g.width));
  pts.push_back(start);
  const auto visible = [&](const Vec2& a, const Vec2& b) {
    const int steps = std::max(1, static_cast<int>((b - a).norm() / (0.1 * g.resolution)));
    for (int i = 0; i <= steps; ++i)
      if (f.clearance(a + (b - a) * (double(i) / steps)) < c) return false;
    return true;
  };
  double length = 0;
  std::size_t anchor = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (i + 1 == pts.size() || !visible(pts[anchor], pts[i + 1])) {
      length += (pts[i] - pts[anchor]).norm();
      anchor = i;
    }
  return length;
}

/// The largest clearance c whose reference path is at most (1 + slack) times
/// the reference path at c_floor: twice it is the widest fixed corridor the
/// map allows under that length budget. `hi` bounds the search (the start and
/// goal's own clearance). Bisection to 2 mm.
inline double widestWithin(const ClearanceField& f, const Vec2& start, const Vec2& goal, double c_floor,
                           double slack, double hi) {
  const double budget = (1.0 + slack) * referenceLength(f, start, goal, c_floor);
  const auto ok = [&](double c) {
    const double l = referenceLength(f, start, goal, c);
    return l > 0 && l <= budget;
  };
  if (ok(hi)) return hi;
  double lo = c_floor;
  while (hi - lo > 0.002) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace cp::planning::test_maps
