#include "planning/grid_search.hpp"

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <memory>
#include <queue>

namespace cp::planning {

double polylineLength(const std::vector<cp::Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

std::vector<cp::Vec2> smoothLineOfSight(const ClearanceField& field, const std::vector<cp::Vec2>& points,
                                        double min_clearance) {
  if (points.size() <= 2) return points;
  std::vector<cp::Vec2> out{points.front()};
  std::size_t anchor = 0;
  std::size_t i = 1;
  while (i + 1 < points.size()) {
    // Keep points[i] only when the anchor cannot see points[i + 1].
    if (!field.segmentClear(points[anchor], points[i + 1], min_clearance)) {
      out.push_back(points[i]);
      anchor = i;
    }
    ++i;
  }
  out.push_back(points.back());
  return out;
}

GridSearch::GridSearch(const ClearanceField& field, int stride) : field_(field), stride_(std::max(1, stride)) {
  const cp::OccupancyGrid& grid = field.grid();
  nx_ = (grid.width + stride_ - 1) / stride_;
  ny_ = (grid.height + stride_ - 1) / stride_;
  clearance_.assign(static_cast<std::size_t>(nx_) * ny_, -std::numeric_limits<float>::infinity());
  position_.assign(clearance_.size(), cp::Vec2::Zero());
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const std::size_t b = static_cast<std::size_t>(cy / stride_) * nx_ + cx / stride_;
      const float c = static_cast<float>(field.cellClearance(cx, cy));
      if (c > clearance_[b]) {
        clearance_[b] = c;
        position_[b] = grid.cellCentre(cx, cy);
      }
    }
}

std::optional<GridPath> GridSearch::shortest(const cp::Vec2& start, const cp::Vec2& goal,
                                             double min_clearance) const {
  const cp::OccupancyGrid& grid = field_.grid();
  int sx = 0, sy = 0, gx = 0, gy = 0;
  grid.worldToCell(start, sx, sy);
  grid.worldToCell(goal, gx, gy);
  if (!grid.inBounds(sx, sy) || !grid.inBounds(gx, gy)) return std::nullopt;
  const int w = nx_;
  const std::size_t n = clearance_.size();
  const auto id = [w](int bx, int by) { return static_cast<std::int32_t>(by * w + bx); };
  const std::int32_t start_id = id(sx / stride_, sy / stride_), goal_id = id(gx / stride_, gy / stride_);
  const float kInf = std::numeric_limits<float>::infinity();
  std::unique_ptr<float[]> g(new float[n]);
  std::unique_ptr<std::int32_t[]> parent(new std::int32_t[n]);
  std::unique_ptr<std::uint8_t[]> closed(new std::uint8_t[n]);
  std::fill_n(g.get(), n, kInf);
  std::fill_n(parent.get(), n, -1);
  std::fill_n(closed.get(), n, std::uint8_t{0});
  const auto at = [&](std::int32_t b) { return b == start_id ? start : (b == goal_id ? goal : position_[b]); };
  const auto heuristic = [&](std::int32_t b) { return static_cast<float>((at(b) - goal).norm()); };
  using Entry = std::pair<float, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[start_id] = 0.0f;
  open.emplace(heuristic(start_id), start_id);
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float thresh = static_cast<float>(min_clearance);
  bool found = false;
  while (!open.empty()) {
    const std::int32_t cur = open.top().second;
    open.pop();
    if (closed[cur]) continue;
    closed[cur] = 1;
    if (cur == goal_id) {
      found = true;
      break;
    }
    const int bx = cur % w, by = cur / w;
    const cp::Vec2 here = at(cur);
    for (int k = 0; k < 8; ++k) {
      const int nbx = bx + kDx[k], nby = by + kDy[k];
      if (nbx < 0 || nby < 0 || nbx >= nx_ || nby >= ny_) continue;
      const std::int32_t nid = id(nbx, nby);
      if (closed[nid] || (clearance_[nid] < thresh && nid != goal_id)) continue;
      const float ng = g[cur] + static_cast<float>((at(nid) - here).norm());
      if (ng < g[nid]) {
        g[nid] = ng;
        parent[nid] = cur;
        open.emplace(ng + heuristic(nid), nid);
      }
    }
  }
  if (!found) return std::nullopt;
  std::vector<cp::Vec2> blocks;
  for (std::int32_t b = parent[goal_id]; b != -1 && b != start_id; b = parent[b]) blocks.push_back(position_[b]);
  std::vector<cp::Vec2> raw{start};
  raw.insert(raw.end(), blocks.rbegin(), blocks.rend());
  raw.push_back(goal);
  GridPath result;
  result.points = smoothLineOfSight(field_, raw, min_clearance);
  result.length = polylineLength(result.points);
  return result;
}

std::optional<GridPath> shortestGridPath(const ClearanceField& field, const cp::Vec2& start,
                                         const cp::Vec2& goal, double min_clearance) {
  return GridSearch(field, 1).shortest(start, goal, min_clearance);
}

}  // namespace cp::planning
