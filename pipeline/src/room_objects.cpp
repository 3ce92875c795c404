#include "pipeline/room_objects.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/geometry.hpp"

namespace cp::pipeline {

namespace {

// Scene coordinates: within 10 km, as every other pose of the scene.
constexpr double kFar = 1e4;

Receptacle readReceptacle(const YamlReader& r) {
  Receptacle rec;
  rec.takes_away = r.get<bool>("takes_away", false);
  if (r.has("rectangle") == r.has("polygon")) r.fail("rectangle", "give either rectangle: [x0, y0, x1, y1] or polygon: [[x, y], ...]");
  if (r.has("rectangle")) {
    const auto v = r.get<std::vector<double>>("rectangle");
    if (v.size() != 4) r.fail("rectangle", "expected [x0, y0, x1, y1]");
    if (!(v[2] > v[0]) || !(v[3] > v[1])) r.fail("rectangle", "needs x1 > x0 and y1 > y0");
    rec.polygon = {{v[0], v[1]}, {v[2], v[1]}, {v[2], v[3]}, {v[0], v[3]}};
  } else {
    const auto pts = r.get<std::vector<std::vector<double>>>("polygon");
    for (const auto& p : pts) {
      if (p.size() != 2 || !std::isfinite(p[0]) || !std::isfinite(p[1]))
        r.fail("polygon", "each corner must be [x, y] with finite numbers");
      rec.polygon.emplace_back(p[0], p[1]);
    }
    if (rec.polygon.size() < 3) r.fail("polygon", "needs at least 3 corners");
    if (rec.area() < 0.0) std::reverse(rec.polygon.begin(), rec.polygon.end());
  }
  for (const Vec2& p : rec.polygon)
    if (std::abs(p.x()) > kFar || std::abs(p.y()) > kFar) r.fail(r.has("rectangle") ? "rectangle" : "polygon", "must lie within +-1e4 m");
  if (!(rec.area() > 1e-4)) r.fail(r.has("rectangle") ? "rectangle" : "polygon", "has no area");
  return rec;
}

}  // namespace

double Receptacle::area() const {
  double a = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) a += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * a;
}

Vec2 Receptacle::centre() const {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : polygon) c += p;
  return polygon.empty() ? c : Vec2(c / static_cast<double>(polygon.size()));
}

bool Receptacle::contains(const Vec2& p) const {
  // Even-odd rule: the polygon need not be convex.
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

void loadRoomObjects(const YamlReader& r, std::vector<RoomObject>& objects, std::optional<Receptacle>& receptacle) {
  if (r.has("receptacle")) receptacle = readReceptacle(r.child("receptacle"));
  if (!r.has("objects")) {
    if (receptacle) r.fail("receptacle", "only with objects: (the room's objects to deliver into it)");
    return;
  }
  const std::vector<YamlReader> list = r.sequence("objects");
  if (list.empty()) r.fail("objects", "expected at least one object");
  std::set<int> tags;
  for (const YamlReader& e : list) {
    RoomObject o;
    o.tag = e.get<int>("tag");
    if (o.tag < 0) e.fail("tag", "must be >= 0 (got " + std::to_string(o.tag) + ")");
    if (!tags.insert(o.tag).second) e.fail("tag", "tag " + std::to_string(o.tag) + " is used by another object");
    o.name = e.get<std::string>("name", "object" + std::to_string(o.tag));
    if (e.has("radius")) o.radius = e.number("radius", 0.01, 2.0);
    if (e.has("goal")) {
      const auto g = e.pair("goal", -kFar, kFar);
      o.goal = Vec2(g[0], g[1]);
    } else if (!receptacle) {
      e.fail("goal", "missing (and the scene has no receptacle: for every object without a goal)");
    }
    if (e.has("object")) o.sim_object = e.get<std::string>("object");
    if (e.has("start")) {
      const auto v = e.get<std::vector<double>>("start");
      if (v.size() != 2 && v.size() != 3) e.fail("start", "expected [x, y] or [x, y, yaw]");
      for (double x : v)
        if (std::abs(x) > kFar) e.fail("start", "must hold numbers within +-1e4");
      o.start = Pose2{v[0], v[1], v.size() == 3 ? v[2] : 0.0};
    }
    objects.push_back(std::move(o));
  }
}

}  // namespace cp::pipeline
