// World's bumper and distance sensors (sim/README.md, "Movers").
#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "sim/random.hpp"
#include "world_impl.hpp"

namespace cp::sim {

bool World::Impl::touches(const b2Body* other) const {
  for (const b2ContactEdge* e = robot->GetContactList(); e != nullptr; e = e->next)
    if (e->contact->IsTouching() && e->other == other) return true;
  return false;
}

bool World::bumperPressed() const {
  const Impl& w = *impl_;
  if (w.obstacles != nullptr && w.touches(w.obstacles)) return true;
  for (const Impl::Mover& m : w.movers)
    if (w.touches(m.body)) return true;
  return false;
}

bool World::bumper() const { return bumperPressed(); }

namespace {

// The first fixture along a ray that is not the robot's.
class NearestHit : public b2RayCastCallback {
 public:
  explicit NearestHit(const b2Body* skip) : skip_(skip) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2& normal, float fraction) override {
    if (fixture->GetBody() == skip_) return -1.0f;  // ignore, go on
    hit = true;
    this->fraction = fraction;
    this->normal = normal;
    polygon = fixture->GetType() == b2Shape::e_polygon;
    return fraction;  // clip the ray here: only nearer hits follow
  }
  bool hit = false;
  float fraction = 1.0f;
  b2Vec2 normal{0.0f, 0.0f};
  bool polygon = false;

 private:
  const b2Body* skip_;
};

// splitmix64: the noise of one reading from (seed, substep, sensor) alone,
// so rangeReadings() is a pure function of the world's state.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

constexpr int kDistanceSensors = 9;  // the Robotino's, 40 degrees apart

}  // namespace

std::vector<cp::RangeReading> World::rangeReadings() const {
  const Impl& w = *impl_;
  const double r = w.params.robot_radius, range = w.params.distance_sensor_range;
  const Vec2 c = fromB2(w.robot->GetPosition());
  const double yaw = w.robot->GetAngle();
  std::vector<cp::RangeReading> out;
  out.reserve(kDistanceSensors);
  for (int i = 0; i < kDistanceSensors; ++i) {
    cp::RangeReading reading;
    reading.bearing = wrapAngle(i * 2.0 * kPi / kDistanceSensors);
    reading.max_range = range;
    const Vec2 u(std::cos(yaw + reading.bearing), std::sin(yaw + reading.bearing));
    // From the centre (the robot's own fixture is skipped), so something
    // already touching the rim is seen at 0 rather than missed.
    NearestHit hit(w.robot);
    w.world.RayCast(&hit, toB2(c), toB2(c + (r + range) * u));
    double d = range;
    if (hit.hit) {
      d = hit.fraction * (r + range) - r;
      // Polygons are inset by Box2D's skin (buildObstacles, buildObject):
      // the true face is that much nearer, more so at a slant.
      if (hit.polygon) d -= b2_polygonRadius / std::max(0.2, std::abs(u.dot(fromB2(hit.normal))));
      if (w.params.distance_sensor_noise > 0.0) {
        Rng rng(mix(w.seed ^ mix(w.substeps * kDistanceSensors + static_cast<std::uint64_t>(i))));
        d += rng.normal(w.params.distance_sensor_noise);
      }
      d = std::clamp(d, 0.0, range);
    }
    reading.distance = d;
    out.push_back(reading);
  }
  return out;
}

}  // namespace cp::sim
