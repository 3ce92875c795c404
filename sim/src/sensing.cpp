#include "sim/sensing.hpp"

#include <cmath>
#include <string>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/random.hpp"
#include "sim/sim_config.hpp"

namespace cp::sim {

namespace {

Observation trueState(const World& world) {
  Observation o;
  o.t = world.time();
  o.robot = world.robotPose();
  o.object = world.objectCentre();
  o.object_radius = world.objectRadius();
  o.object_yaw = world.objectPose().yaw;
  return o;
}

class PerfectSensing final : public SensingModel {
 public:
  Observation sense(const World& world) override { return trueState(world); }
};

// Keeps the true states of the last `latency` seconds and reports the one
// captured `latency` ago (linearly interpolated between ticks), with noise.
class NoisySensing final : public SensingModel {
 public:
  // The object's yaw noise comes from a stream of its own, so the other
  // values' noise is the same draw for draw as before the yaw was sensed.
  NoisySensing(const NoiseParams& p, std::uint64_t seed) : p_(p), rng_(seed), yaw_rng_(seed + 0x5851f42d4c957f2dULL) {
    radius_bias_ = rng_.normal(p_.radius_sigma);
  }

  Observation sense(const World& world) override {
    history_.push_back(trueState(world));
    const double capture = history_.back().t - p_.latency;
    while (history_.size() > 2 && history_[1].t <= capture) history_.pop_front();
    Observation o = interpolate(capture);
    o.robot.x += rng_.normal(p_.position_sigma);
    o.robot.y += rng_.normal(p_.position_sigma);
    o.robot.yaw = wrapAngle(o.robot.yaw + rng_.normal(p_.yaw_sigma));
    o.object.x() += rng_.normal(p_.position_sigma);
    o.object.y() += rng_.normal(p_.position_sigma);
    o.object_radius = std::max(0.0, o.object_radius + radius_bias_);
    o.object_yaw = wrapAngle(o.object_yaw + yaw_rng_.normal(p_.yaw_sigma));
    robot_lost_ = dropout(robot_lost_);
    object_lost_ = dropout(object_lost_);
    if (robot_lost_) {
      o.robot = last_.robot;
      o.robot_seen = false;
    }
    if (object_lost_) {
      o.object = last_.object;
      o.object_yaw = last_.object_yaw;
      o.object_seen = false;
    }
    if (!has_last_) {  // nothing to hold yet: the first observation is always seen
      o.robot_seen = o.object_seen = true;
      robot_lost_ = object_lost_ = false;
      has_last_ = true;
    }
    last_ = o;
    return o;
  }

 private:
  bool dropout(bool was_lost) {
    const double p = was_lost ? p_.dropout_persistence : p_.dropout_prob;
    return rng_.bernoulli(p);
  }

  Observation interpolate(double capture) const {
    const Observation& a = history_.front();
    if (history_.size() == 1 || capture <= a.t) {
      Observation o = a;
      return o;
    }
    const Observation& b = history_[1];
    const double s = b.t > a.t ? std::clamp((capture - a.t) / (b.t - a.t), 0.0, 1.0) : 1.0;
    Observation o = a;
    o.t = a.t + s * (b.t - a.t);
    o.robot.x = a.robot.x + s * (b.robot.x - a.robot.x);
    o.robot.y = a.robot.y + s * (b.robot.y - a.robot.y);
    o.robot.yaw = wrapAngle(a.robot.yaw + s * angleDiff(b.robot.yaw, a.robot.yaw));
    o.object = a.object + s * (b.object - a.object);
    o.object_yaw = wrapAngle(a.object_yaw + s * angleDiff(b.object_yaw, a.object_yaw));
    return o;
  }

  NoiseParams p_;
  Rng rng_;
  Rng yaw_rng_;
  double radius_bias_ = 0.0;
  std::deque<Observation> history_;
  Observation last_;
  bool has_last_ = false;
  bool robot_lost_ = false;
  bool object_lost_ = false;
};

}  // namespace

// Every key within its declared range (sim_config.cpp); a dropout chance of
// 1 would hide a target for good (persistence 1: once it is gone), so both
// stay below 1, which a closed range cannot say.
void validate(const NoiseParams& p) {
  checkDeclared(p, noiseParamDecls(), "sim.noise");
  const auto belowOne = [](double v, const char* key) {
    if (!(v < 1.0)) throw InputError(std::string("sim.noise.") + key + ": must be < 1 (got " + declaredNumberText(v) + ")");
  };
  belowOne(p.dropout_prob, "dropout_prob");
  belowOne(p.dropout_persistence, "dropout_persistence");
}

std::unique_ptr<SensingModel> makePerfectSensing() { return std::make_unique<PerfectSensing>(); }

std::unique_ptr<SensingModel> makeNoisySensing(const NoiseParams& params, std::uint64_t seed) {
  validate(params);
  return std::make_unique<NoisySensing>(params, seed);
}

}  // namespace cp::sim
