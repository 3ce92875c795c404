#include "world_layers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "figure_stream.hpp"
#include "series.hpp"

namespace cp::plots::detail {

namespace {
void fillPolygon(plstream& pls, const std::vector<Vec2>& pts) {
  std::vector<PLFLT> x, y;
  for (const Vec2& p : pts) {
    x.push_back(p.x());
    y.push_back(p.y());
  }
  pls.fill(static_cast<PLINT>(x.size()), x.data(), y.data());
}

// Unit normal (left of the direction of travel) at waypoint i, averaged over
// the adjacent segments so that the edges stay continuous at bends.
Vec2 normalAt(const Path& path, std::size_t i) {
  Vec2 d = Vec2::Zero();
  if (i + 1 < path.size()) d += (path[i + 1] - path[i]).normalized();
  if (i > 0) d += (path[i] - path[i - 1]).normalized();
  if (d.norm() < 1e-12) return Vec2(0.0, 1.0);
  d.normalize();
  return Vec2(-d.y(), d.x());
}
}  // namespace

void addMapExtent(RangeBuilder& x, RangeBuilder& y, const OccupancyGrid& map) {
  for (const Vec2& corner : {Vec2(0, 0), Vec2(map.widthMetres(), 0), Vec2(0, map.heightMetres()),
                             Vec2(map.widthMetres(), map.heightMetres())}) {
    const Vec2 w = map.origin.transformToWorld(corner);
    x.add(w.x());
    y.add(w.y());
  }
}

void addCorridorExtent(RangeBuilder& x, RangeBuilder& y, const Corridor& corridor) {
  const Path& path = corridor.path();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double h = 0.5 * corridor.widthAt(i);
    x.add(path[i].x() - h);
    x.add(path[i].x() + h);
    y.add(path[i].y() - h);
    y.add(path[i].y() + h);
  }
}

void drawOccupancy(plstream& pls, const OccupancyGrid& map) {
  if (map.width <= 0 || map.height <= 0 || map.cells.size() != static_cast<std::size_t>(map.width) * map.height)
    return;
  const double res = map.resolution;
  for (int cy = 0; cy < map.height; ++cy) {
    int cx = 0;
    while (cx < map.width) {
      const std::uint8_t c = map.at(cx, cy);
      int end = cx + 1;
      while (end < map.width && map.at(end, cy) == c) ++end;
      if (c != 0) {
        pls.col0(c == 1 ? kObstacle : kUnknownGrey);
        fillPolygon(pls, {map.origin.transformToWorld(Vec2(cx * res, cy * res)),
                          map.origin.transformToWorld(Vec2(end * res, cy * res)),
                          map.origin.transformToWorld(Vec2(end * res, (cy + 1) * res)),
                          map.origin.transformToWorld(Vec2(cx * res, (cy + 1) * res))});
      }
      cx = end;
    }
  }
}

void drawCorridor(plstream& pls, const Corridor& corridor) {
  const Path& path = corridor.path();
  if (path.empty()) return;
  pls.col0(kCorridorFill);
  constexpr int kDiscSides = 32;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double h = 0.5 * corridor.widthAt(i);
    std::vector<Vec2> disc;
    for (int k = 0; k < kDiscSides; ++k) {
      const double a = 2.0 * kPi * k / kDiscSides;
      disc.push_back(path[i] + h * Vec2(std::cos(a), std::sin(a)));
    }
    fillPolygon(pls, disc);
    if (i + 1 < path.size()) {
      const Vec2 d = (path[i + 1] - path[i]).normalized();
      const Vec2 n(-d.y(), d.x());
      const double h1 = 0.5 * corridor.widthAt(i + 1);
      fillPolygon(pls, {path[i] + h * n, path[i + 1] + h1 * n, path[i + 1] - h1 * n, path[i] - h * n});
    }
  }
  // The edge: the path offset by +-w/2 and the round caps at its ends, as
  // one closed loop; where the band folds over itself (a bend tighter than
  // w/2) a point of the loop lies inside the band and is left out.
  std::vector<Vec2> loop;
  const auto cap = [&](std::size_t i, double from_angle) {
    const double h = 0.5 * corridor.widthAt(i);
    for (int k = 1; k < kDiscSides / 2; ++k) {
      const double a = from_angle - kPi * k / (kDiscSides / 2);  // clockwise: around the end
      loop.push_back(path[i] + h * Vec2(std::cos(a), std::sin(a)));
    }
  };
  const auto angleOf = [](const Vec2& v) { return std::atan2(v.y(), v.x()); };
  for (std::size_t i = 0; i < path.size(); ++i) loop.push_back(path[i] + 0.5 * corridor.widthAt(i) * normalAt(path, i));
  cap(path.size() - 1, angleOf(normalAt(path, path.size() - 1)));
  for (std::size_t i = path.size(); i-- > 0;) loop.push_back(path[i] - 0.5 * corridor.widthAt(i) * normalAt(path, i));
  cap(0, angleOf(-normalAt(path, 0)));
  loop.push_back(loop.front());
  constexpr double kGap = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> ex, ey, px, py;
  for (const Vec2& q : loop) {
    const PathProjection pr = path.project(q);
    const bool inside = pr.distance < 0.98 * 0.5 * corridor.widthAtArc(pr.s);
    ex.push_back(inside ? kGap : q.x());
    ey.push_back(inside ? kGap : q.y());
  }
  for (const Vec2& q : path.points()) {
    px.push_back(q.x());
    py.push_back(q.y());
  }
  pls.col0(kCorridorEdge);
  pls.width(1.5);
  drawBrokenLine(pls, ex, ey);
  pls.col0(kRed);
  pls.width(2.0);
  drawBrokenLine(pls, px, py);
  pls.width(1.0);
}

void drawDisc(plstream& pls, const Vec2& c, double r, PLINT ink, double line_width, bool fill) {
  if (!isFinite(c) || !std::isfinite(r) || r <= 0.0) return;
  pls.col0(ink);
  pls.width(line_width);
  pls.arc(c.x(), c.y(), r, r, 0.0, 360.0, 0.0, fill ? 1 : 0);
  pls.width(1.0);
}

void drawSymbols(plstream& pls, std::span<const double> x, std::span<const double> y, PLINT ink, double scale,
                 const char* symbol) {
  std::vector<PLFLT> xs, ys;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  if (xs.empty()) return;
  pls.col0(ink);
  setTextSize(pls, scale);
  pls.string(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), symbol);
  setTextSize(pls, 1.0);
}

}  // namespace cp::plots::detail
