#include "trajectory_panel.hpp"

#include <algorithm>
#include <cmath>

#include "figure_stream.hpp"
#include "legend.hpp"
#include "series.hpp"
#include "world_layers.hpp"

namespace cp::plots::detail {

namespace {

// Symbols as PLplot unicode escapes.
const char* const kDot = "#[0x25cf]";
const char* const kCircle = "#[0x25cb]";
const char* const kCross = "#[0x2715]";

struct Tracks {
  std::vector<double> rx, ry, ox, oy, tx, ty;
};

Tracks tracksOf(std::span<const TelemetryRow> trace) {
  Tracks t;
  Vec2 last_target(kNaN, kNaN);
  for (const TelemetryRow& r : trace) {
    t.rx.push_back(r.robot_x);
    t.ry.push_back(r.robot_y);
    t.ox.push_back(r.object_x);
    t.oy.push_back(r.object_y);
    // The target point moves in steps along the path; one dot per 10 cm of
    // its travel keeps them readable however long the push.
    const Vec2 target(r.target_x, r.target_y);
    if (isFinite(target) && !(isFinite(last_target) && (target - last_target).norm() < 0.1)) {
      t.tx.push_back(target.x());
      t.ty.push_back(target.y());
      last_target = target;
    }
  }
  return t;
}

std::pair<Range, Range> viewOf(const TrajectoryPanel& p, const Tracks& t) {
  RangeBuilder x, y;
  if (p.map) addMapExtent(x, y, *p.map);
  addCorridorExtent(x, y, p.corridor);
  x.add(t.rx), x.add(t.ox), y.add(t.ry), y.add(t.oy);
  for (const auto& v : {p.goal, p.start})
    if (v) x.add(v->x()), y.add(v->y());
  // Without a map, room for the robot disc at the edge; a map's edge is a wall.
  const double margin = p.map ? 0.0 : 0.3;
  Range rx = x.padded(0.0, {-1.0, 1.0}), ry = y.padded(0.0, {-1.0, 1.0});
  return {{rx.lo - margin, rx.hi + margin}, {ry.lo - margin, ry.hi + margin}};
}

// First and last sample where both coordinates are known.
std::optional<Vec2> firstFinite(std::span<const double> x, std::span<const double> y, bool from_end) {
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = from_end ? n - 1 - k : k;
    if (std::isfinite(x[i]) && std::isfinite(y[i])) return Vec2(x[i], y[i]);
  }
  return std::nullopt;
}

double objectRadiusOf(const TrajectoryPanel& p) {
  for (auto it = p.trace.rbegin(); it != p.trace.rend(); ++it)
    if (std::isfinite(it->object_r) && it->object_r > 0.0) return it->object_r;
  return p.corridor.objectRadius();
}

std::vector<LegendEntry> legendOf(const TrajectoryPanel& p, const Tracks& t) {
  std::vector<LegendEntry> legend{{"corridor", LegendEntry::Kind::Box, kCorridorFill},
                                  {"path", LegendEntry::Kind::Line, kRed}};
  if (!t.tx.empty()) legend.push_back({"target points", LegendEntry::Kind::Symbol, kGreen});
  if (firstFinite(t.rx, t.ry, false)) legend.push_back({"robot", LegendEntry::Kind::Line, kBlue});
  if (firstFinite(t.ox, t.oy, false)) legend.push_back({"object", LegendEntry::Kind::Line, kOrange});
  if (p.start) legend.push_back({"object start", LegendEntry::Kind::Symbol, kOrange, 1, 2.0, kCircle});
  if (p.goal) legend.push_back({"goal", LegendEntry::Kind::Symbol, kGoalInk, 1, 2.0, kCross});
  return legend;
}

void drawTrack(plstream& pls, std::span<const double> x, std::span<const double> y, double radius, PLINT ink) {
  const auto first = firstFinite(x, y, false), last = firstFinite(x, y, true);
  if (!first) return;
  pls.col0(ink);
  pls.width(2.0);
  drawBrokenLine(pls, x, y);
  drawDisc(pls, *first, radius, ink, 1.0);  // start: thin
  drawDisc(pls, *last, radius, ink, 2.5);   // end: bold
}

}  // namespace

Margins trajectoryMargins(const TrajectoryPanel& p) {
  Margins m = kWorldMargins;
  m.right = std::max(m.right, legendWidthChars(legendOf(p, tracksOf(p.trace))) + 0.5);
  return m;
}

void drawTrajectoryPanel(plstream& pls, const Cell& cell, const TrajectoryPanel& p) {
  const Tracks t = tracksOf(p.trace);
  const auto [xr, yr] = viewOf(p, t);
  placePanel(pls, cell, trajectoryMargins(p), xr, yr, /*equal_aspect=*/true);
  if (p.map) drawOccupancy(pls, *p.map);
  drawCorridor(pls, p.corridor);
  drawSymbols(pls, t.tx, t.ty, kGreen, 0.6, kDot);
  const double r_object = objectRadiusOf(p);
  drawTrack(pls, t.rx, t.ry, p.corridor.robotRadius(), kBlue);
  drawTrack(pls, t.ox, t.oy, r_object, kOrange);
  if (p.start) drawDisc(pls, *p.start, r_object, kOrange, 2.0);
  if (p.goal) {
    const std::vector<double> gx{p.goal->x()}, gy{p.goal->y()};
    drawSymbols(pls, gx, gy, kGoalInk, 1.6, kCross);
  }
  pls.width(1.0);
  drawFrame(pls, {p.title, "x [m]", "y [m]"}, {.grid = false});
  if (p.trace.empty() && !p.start) noteInPanel(pls, "no samples");
  drawLegend(pls, legendOf(p, t));
}


double trajectoryAspect(const TrajectoryPanel& p) {
  const auto [xr, yr] = viewOf(p, tracksOf(p.trace));
  return std::clamp((yr.hi - yr.lo) / std::max(1e-9, xr.hi - xr.lo), 0.25, 1.6);
}

}  // namespace cp::plots::detail
