#include "pipeline/box_delivery.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/random.hpp"

namespace cp::pipeline {

namespace {

constexpr double kResolution = 0.05;  // m per map cell
constexpr int kPlacementTries = 2000;

Rect square(const Vec2& centre, double size) {
  return {centre - Vec2(0.5 * size, 0.5 * size), centre + Vec2(0.5 * size, 0.5 * size)};
}

// The map: the room's floor with one blocked cell all round (the walls, so
// the room's inside is exactly width x height from (0, 0)) and the obstacles.
OccupancyGrid roomMap(double width, double height, const std::vector<Rect>& obstacles) {
  OccupancyGrid g;
  g.resolution = kResolution;
  g.width = static_cast<int>(std::lround(width / kResolution)) + 2;
  g.height = static_cast<int>(std::lround(height / kResolution)) + 2;
  g.origin = Pose2{-kResolution, -kResolution, 0.0};
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Vec2 c = g.cellCentre(cx, cy);
      bool blocked = cx == 0 || cy == 0 || cx == g.width - 1 || cy == g.height - 1;
      for (const Rect& r : obstacles) blocked = blocked || r.contains(c);
      if (blocked) g.cells[static_cast<std::size_t>(cy) * g.width + cx] = 1;
    }
  return g;
}

sim::ObjectSpec boxSpec(int k) {
  sim::ObjectSpec s;
  s.name = "box" + std::to_string(k);
  s.description = "Bench-Push box, 0.44 m square";
  s.parts = {sim::makeBoxPart(kBoxSize, kBoxSize)};
  s.mass = kBoxMass;
  s.friction.coefficient = kBoxFriction;
  s.height = 0.3;
  s.colour_rgb = {190, 140, 70};
  sim::finalizeObjectSpec(s, s.name);
  return s;
}

}  // namespace

double Rect::distance(const Vec2& p) const {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

double Rect::distance(const Rect& o) const {
  const double dx = std::max({lo.x() - o.hi.x(), 0.0, o.lo.x() - hi.x()});
  const double dy = std::max({lo.y() - o.hi.y(), 0.0, o.lo.y() - hi.y()});
  return std::hypot(dx, dy);
}

BoxDeliveryLayout parseBoxDeliveryLayout(const std::string& text, const std::string& option) {
  if (text == "empty") return BoxDeliveryLayout::Empty;
  if (text == "small_columns") return BoxDeliveryLayout::SmallColumns;
  if (text == "large_columns") return BoxDeliveryLayout::LargeColumns;
  if (text == "divider") return BoxDeliveryLayout::Divider;
  throw InputError(option + ": must be empty, small_columns, large_columns or divider (got '" + text + "')");
}

std::string layoutName(BoxDeliveryLayout layout) {
  switch (layout) {
    case BoxDeliveryLayout::Empty: return "empty";
    case BoxDeliveryLayout::SmallColumns: return "small_columns";
    case BoxDeliveryLayout::LargeColumns: return "large_columns";
    case BoxDeliveryLayout::Divider: return "divider";
  }
  return "empty";
}

BoxDeliveryRoom makeBoxDelivery(BoxDeliveryLayout layout, bool large, std::uint64_t seed) {
  BoxDeliveryRoom b;
  b.height = large ? 10.0 : 5.0;
  const int boxes = large ? 20 : 10;
  sim::Rng rng(seed * 0x9e3779b97f4a7c15ULL + 0x626f78ULL);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  b.receptacle = {Vec2(b.width - kReceptacleSize, b.height - kReceptacleSize), Vec2(b.width, b.height)};

  if (layout == BoxDeliveryLayout::Divider) {
    const double y = 0.5 * b.height;
    b.obstacles.push_back({Vec2(b.width - kDividerLength, y - 0.5 * kDividerWidth), Vec2(b.width, y + 0.5 * kDividerWidth)});
  } else if (layout != BoxDeliveryLayout::Empty) {
    const int most = layout == BoxDeliveryLayout::SmallColumns ? 2 : 7;
    b.columns_drawn = 1 + static_cast<int>(std::floor(rng.uniform() * most));
    const double m = kColumnWallClearance + 0.5 * kColumnSize;
    for (int tries = 0; tries < kPlacementTries && static_cast<int>(b.obstacles.size()) < b.columns_drawn; ++tries) {
      const Rect c = square(Vec2(uniform(m, b.width - m), uniform(m, b.height - m)), kColumnSize);
      bool ok = c.distance(b.receptacle) >= kColumnWallClearance;  // the receptacle's mouth stays open
      for (const Rect& o : b.obstacles) ok = ok && c.distance(o) >= kColumnGap;
      if (ok) b.obstacles.push_back(c);
    }
  }

  TidyRoom& room = b.room;
  room.map = roomMap(b.width, b.height, b.obstacles);
  room.map_name = "box-delivery " + layoutName(layout) + (large ? " large" : "") + " seed " + std::to_string(seed);
  Receptacle rec;
  rec.polygon = {b.receptacle.lo, Vec2(b.receptacle.hi.x(), b.receptacle.lo.y()), b.receptacle.hi,
                 Vec2(b.receptacle.lo.x(), b.receptacle.hi.y())};
  rec.takes_away = true;  // the benchmark's rule
  room.receptacle = rec;

  // Boxes and then the robot, each where its disc keeps the placement gap
  // from walls, obstacles, the receptacle and everything placed before.
  const sim::ObjectSpec spec0 = boxSpec(0);
  const double r = spec0.bounding_radius;
  std::vector<std::pair<Vec2, double>> placed;
  auto freeAt = [&](const Vec2& p, double radius) {
    const double keep = radius + kBoxPlacementGap;
    if (p.x() < keep || p.y() < keep || p.x() > b.width - keep || p.y() > b.height - keep) return false;
    if (b.receptacle.distance(p) < keep) return false;
    for (const Rect& o : b.obstacles)
      if (o.distance(p) < keep) return false;
    for (const auto& [q, rq] : placed)
      if ((p - q).norm() < radius + rq + kBoxPlacementGap) return false;
    return true;
  };
  auto place = [&](double radius, const std::string& what) {
    for (int tries = 0; tries < kPlacementTries; ++tries) {
      const Vec2 p(uniform(0.0, b.width), uniform(0.0, b.height));
      if (freeAt(p, radius)) {
        placed.emplace_back(p, radius);
        return p;
      }
    }
    throw InputError("box-delivery: no free place left for " + what + " (seed " + std::to_string(seed) + ")");
  };
  for (int k = 0; k < boxes; ++k) {
    TidyObject o;
    o.spec = boxSpec(k);
    o.name = o.spec.name;
    o.tag = 100 + k;
    const Vec2 p = place(r, o.name);
    o.start = Pose2{p.x(), p.y(), uniform(-kPi, kPi)};
    room.objects.push_back(std::move(o));
  }
  const Vec2 robot = place(0.23, "the robot");
  room.robot_start = Pose2{robot.x(), robot.y(), uniform(-kPi, kPi)};
  return b;
}

}  // namespace cp::pipeline
