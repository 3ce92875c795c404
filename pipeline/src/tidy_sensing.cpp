#include "pipeline/tidy_sensing.hpp"

#include "core/errors.hpp"
#include "pipeline/room_range_filter.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/tidy_vision_sensing.hpp"
#include "sim/random.hpp"
#include "sim/sensing.hpp"

namespace cp::pipeline {

namespace {

// The world's truth, with the noise model's position noise when noisy: each
// look draws fresh noise from one seeded stream of the run's own, and each
// push runs on the noise model seeded by its number.
class ModelSensing : public TidySensing {
 public:
  ModelSensing(bool noisy, const Scene& scene, sim::World& world)
      : noisy_(noisy), scene_(scene), world_(world), rng_(scene.sim.seed + 0x7469647955ULL) {}

  Vec2 sensed(int j) override {
    Vec2 p = world_.objectCentre(j);
    if (noisy_) {
      const double s = scene_.sim.noise.position_sigma;
      p += Vec2(rng_.normal(s), rng_.normal(s));
    }
    return p;
  }

  StateSource& pushSource(int k, int pushed) override {
    filter_.reset();
    source_.reset();
    const double dt = 1.0 / scene_.sim.control_rate;
    std::unique_ptr<sim::SensingModel> model =
        noisy_ ? sim::makeNoisySensing(scene_.sim.noise, scene_.sim.seed + 1000003ULL * (k + 1))
               : sim::makePerfectSensing();
    source_ = std::make_unique<SimStateSource>(world_, dt, std::move(model));
    // The other objects where the sensing model would see them (true centre
    // plus its noise).
    filter_ = std::make_unique<RoomRangeFilter>(
        *source_,
        [this, pushed] {
          std::vector<MovingObstacle> discs;
          for (int j = 0; j < world_.objectCount(); ++j)
            if (j != pushed && !world_.objectRemoved(j)) {
              MovingObstacle m;
              m.position = sensed(j);
              m.radius = world_.objectRadius(j);
              discs.push_back(m);
            }
          return discs;
        },
        scene_.robot_radius, scene_.monitor.object_tolerance);
    return *filter_;
  }

 private:
  bool noisy_;
  const Scene& scene_;
  sim::World& world_;
  sim::Rng rng_;
  std::unique_ptr<SimStateSource> source_;
  std::unique_ptr<RoomRangeFilter> filter_;
};

}  // namespace

void checkTidySensing(const std::string& sensing) {
  if (sensing != "noisy" && sensing != "perfect" && sensing != "vision")
    throw InputError("--sensing: tidy senses noisy, perfect or vision (got '" + sensing + "')");
}

std::unique_ptr<TidySensing> makeTidySensing(const std::string& sensing, const Scene& scene, const TidyRoom& room,
                                             sim::World& world) {
  checkTidySensing(sensing);
  if (sensing == "vision") return makeVisionTidySensing(scene, room, world);
  return std::make_unique<ModelSensing>(sensing == "noisy", scene, world);
}

}  // namespace cp::pipeline
