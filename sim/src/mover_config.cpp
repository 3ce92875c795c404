#include "sim/mover_config.hpp"

#include <string>

namespace cp::sim {

namespace {

// m: any room the project maps (positions), a person's or robot's size.
constexpr double kMaxCoordinate = 1e3;
constexpr double kMinRadius = 0.05, kMaxRadius = 1.0;
// m/s: from a slow shuffle to a run (people walk 0.3-1.4 m/s).
constexpr double kMinSpeed = 0.05, kMaxSpeed = 3.0;
constexpr double kMaxWait = 86400.0;  // s, a day: start delay and pauses

MoverKind readKind(const YamlReader& r) {
  const std::string kind = r.get<std::string>("kind", "person");
  if (kind == "person") return MoverKind::Person;
  if (kind == "robot") return MoverKind::Robot;
  r.fail("kind", "must be person or robot (got '" + kind + "')");
}

MoverWaypoint readWaypoint(const YamlReader& r) {
  MoverWaypoint wp;
  wp.position = Vec2(r.number("x", -kMaxCoordinate, kMaxCoordinate), r.number("y", -kMaxCoordinate, kMaxCoordinate));
  wp.speed = r.number("speed", wp.speed, kMinSpeed, kMaxSpeed);
  wp.pause_s = r.number("pause", wp.pause_s, 0.0, kMaxWait);
  return wp;
}

}  // namespace

std::vector<MoverSpec> readMovers(const YamlReader& section, const std::string& key) {
  std::vector<MoverSpec> out;
  if (!section.has(key)) return out;
  for (const YamlReader& r : section.sequence(key)) {
    MoverSpec m;
    m.kind = readKind(r);
    m.radius = r.number("radius", m.radius, kMinRadius, kMaxRadius);
    const auto start = r.pair("start", -kMaxCoordinate, kMaxCoordinate);
    m.start = Vec2(start[0], start[1]);
    m.start_delay_s = r.number("start_delay", m.start_delay_s, 0.0, kMaxWait);
    m.loop = r.get<bool>("loop", m.loop);
    if (r.has("route"))
      for (const YamlReader& wp : r.sequence("route")) m.route.push_back(readWaypoint(wp));
    if (m.loop && m.route.empty()) r.fail("loop", "needs a route (got loop: true without one)");
    out.push_back(m);
  }
  return out;
}

}  // namespace cp::sim
