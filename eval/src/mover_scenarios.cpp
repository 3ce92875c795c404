#include "eval/mover_scenarios.hpp"

#include <algorithm>
#include <random>

#include "core/errors.hpp"

namespace cp::eval {

namespace {

/// A person's radius and walking speed (m, m/s): 0.2-0.3 m, 0.5-1.4 m/s.
constexpr double kRadiusMin = 0.2, kRadiusMax = 0.3;
constexpr double kSpeedMin = 0.5, kSpeedMax = 1.4;
/// m past the corridor's edge where a route begins or ends.
constexpr double kOutside = 1.0;

struct Frame {
  Vec2 point, tangent, normal;
};

Frame frameAt(const Path& path, double s) {
  Frame f;
  f.point = path.pointAt(s);
  f.tangent = path.tangentAt(s);
  f.normal = Vec2(-f.tangent.y(), f.tangent.x());
  return f;
}

sim::MoverWaypoint to(const Vec2& p, double speed, double pause = 0.0) {
  sim::MoverWaypoint w;
  w.position = p;
  w.speed = speed;
  w.pause_s = pause;
  return w;
}

}  // namespace

const std::vector<std::string>& moverScenarioNames() {
  static const std::vector<std::string> names{"crossing", "oncoming", "standing", "beside", "mixed"};
  return names;
}

void validateMoverScenario(const std::string& kind) {
  const auto& n = moverScenarioNames();
  if (std::find(n.begin(), n.end(), kind) != n.end()) return;
  throw InputError("--movers: must be crossing, oncoming, standing, beside or mixed (got '" + kind + "')");
}

MoverScenario drawMoverScenario(const std::string& kind, const Path& path, double width, std::uint64_t seed) {
  validateMoverScenario(kind);
  std::mt19937_64 rng(seed ^ 0x6d6f766572ULL);  // a stream of its own: the trial's other draws stay as they were
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  MoverScenario sc;
  sc.kind = kind;
  if (kind == "mixed") sc.kind = moverScenarioNames()[std::min<std::size_t>(3, static_cast<std::size_t>(4 * unit(rng)))];
  const double length = path.length();
  const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
  sim::MoverSpec m;
  m.radius = between(kRadiusMin, kRadiusMax);
  const double speed = between(kSpeedMin, kSpeedMax);
  const double out = 0.5 * width + m.radius + kOutside;
  // Where the object will be: it starts at s = 0 and makes about
  // kObjectPace along the path (Table I pushes: 5.5 m in 46 s), so routes
  // meant to be ahead of it are placed ahead of where it will be when the
  // person arrives (a simulated person stands for a robot at rest, so a
  // route through the stopped robot would wait for ever).
  constexpr double kObjectPace = 0.12;  // m/s
  auto ahead = [&](double delay, double lo, double hi) {
    return std::clamp(kObjectPace * delay + between(lo, hi), std::min(lo, length), std::max(0.0, length - 0.3));
  };
  if (sc.kind == "crossing") {
    m.start_delay_s = between(0.0, 20.0);
    const Frame f = frameAt(path, ahead(m.start_delay_s, 1.2, 2.5));
    m.start = f.point + side * out * f.normal;
    m.route = {to(f.point - side * out * f.normal, speed)};
  } else if (sc.kind == "oncoming") {
    // From beyond the goal along the corridor towards the robot, then out
    // of it sideways at 55-75 % of the way, before the push gets there.
    const double s_turn = between(0.55, 0.75) * length;
    const Frame end = frameAt(path, length);
    const Frame turn = frameAt(path, s_turn);
    const double offset = between(-0.25, 0.25) * width;
    m.start = end.point + 0.5 * end.tangent + offset * end.normal;
    m.start_delay_s = between(0.0, 3.0);
    m.route = {to(turn.point + offset * turn.normal, std::clamp(speed, 0.6, 1.2)),
               to(turn.point + side * out * turn.normal, speed)};
  } else if (sc.kind == "standing") {
    m.start_delay_s = between(0.0, 10.0);
    const Frame f = frameAt(path, ahead(m.start_delay_s, 1.5, 3.0));
    const Vec2 stand = f.point + between(-0.25, 0.25) * width * f.normal;
    m.start = f.point + side * out * f.normal;
    m.route = {to(stand, speed, between(5.0, 15.0)), to(f.point - side * out * f.normal, speed)};
  } else {  // beside: just outside the corridor's edge, all trial long
    const Frame f = frameAt(path, between(1.0, std::max(1.0, length - 0.5)));
    m.start = f.point + side * (0.5 * width + m.radius + between(0.05, 0.3)) * f.normal;
  }
  sc.movers.push_back(m);
  return sc;
}

}  // namespace cp::eval
