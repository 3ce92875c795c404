#pragma once
// What the controller sees of the simulated world: the robot pose and the
// object's bounding circle, perfectly or through a noisy, late and
// occasionally blind sensor (a stand-in for the overhead camera + tag
// detection; the vision mode that runs the real perception on rendered
// frames is built outside sim, which must not depend on perception).
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>

#include "core/geometry.hpp"
#include "sim/world.hpp"

namespace cp::sim {

struct Observation {
  double t = 0.0;              ///< s, world time at which the state was captured (latency included)
  Pose2 robot;                 ///< world frame
  Vec2 object = Vec2::Zero();  ///< bounding-circle centre, world frame
  double object_radius = 0.0;  ///< m
  /// rad, the object body's yaw (the yaw its tag gives), world frame
  double object_yaw = std::numeric_limits<double>::quiet_NaN();
  bool robot_seen = true;      ///< false: robot not detected this time (robot holds the last value)
  bool object_seen = true;     ///< false: object not detected (object holds the last value)
};

class SensingModel {
 public:
  virtual ~SensingModel() = default;
  /// Called once per control tick with the world at its current time.
  virtual Observation sense(const World& world) = 0;
};

/// The true state, now.
std::unique_ptr<SensingModel> makePerfectSensing();

struct NoiseParams {
  double position_sigma = 0.005;   ///< m, white noise on robot and object positions (per axis)
  double yaw_sigma = 0.01;         ///< rad, white noise on the robot's and the object's yaw
  double radius_sigma = 0.0;       ///< m, per-run bias of the object radius estimate (drawn once)
  double latency = 0.05;           ///< s, age of the state reported (camera + processing delay)
  double dropout_prob = 0.02;      ///< chance per tick that a target is not seen (independent per target)
  /// Chance that a dropout continues on the next tick (0 = isolated dropouts;
  /// 0.8 = bursts of ~5 ticks, like a tag occluded by the robot).
  double dropout_persistence = 0.0;
};

/// Throws cp::InputError naming the parameter when a value is out of range.
void validate(const NoiseParams& params);

/// Noisy sensing, seeded: the same seed and the same sequence of sense()
/// calls give the same observations.
std::unique_ptr<SensingModel> makeNoisySensing(const NoiseParams& params, std::uint64_t seed);

}  // namespace cp::sim
