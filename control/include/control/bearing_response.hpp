#pragma once
// [ours] A non-parametric model of how THIS object moves when pushed, keyed
// by where the robot touches it: the contact bearing, the angle of the line
// from the object's centre to the robot in the object's own frame.
//
// Why not the linear mobility of object_response.hpp: a disc pushing a box
// passes on the normal of the face it touches (within the bumper's friction
// cone), so the map from where the robot stands to how the object moves is
// piecewise, one piece per face, not the linear map a 2x2 mobility can hold.
// On a caster cart whose rolling axis lies on its diagonal every push near
// the path falls in one face's piece and the linear fit never pins the axis
// down. Here each bearing keeps its own answer.
//
// The circle of bearings is cut into kBins bins. Each holds, forgotten and
// summed with a Gaussian kernel (width `width` rad) over the bearings of the
// pushes seen: the weight of evidence, the sum of the motion's unit direction
// (body frame) and the sum of the object's rotation per metre travelled.
// Forgetting is local: a bin forgets by the share of a push it receives, so
// what was learned on one face is kept while the robot pushes another (the
// response is the body's, it does not change when the object turns). The
// prior at every bin, worth `prior_weight` pushes and never forgotten, is the
// isotropic object: pushed from bearing b it moves along -b and does not turn.
// O(kBins) per push and per query, no allocation.
#include <array>

#include "core/geometry.hpp"

namespace cp::control {

struct BearingResponseConfig {
  double width = 0.35;        ///< rad: the kernel's standard deviation over bearings
  double memory = 10.0;       ///< pushes: a bin forgets by (its kernel share) / memory per push
  double prior_weight = 2.0;  ///< pushes the isotropic prior is worth at every bin
};

/// What the model expects of a push from one bearing.
struct BearingPrediction {
  Vec2 direction = Vec2::UnitX();  ///< unit, body frame: where the object moves
  double rotation = 0.0;           ///< rad/m: how far it turns per metre it moves (CCW +)
  double evidence = 0.0;           ///< forgotten pushes learned at this bearing (0: the prior alone)
  /// rad: the circular standard deviation of the motions learned here
  /// (0 with the prior alone): large where pushes from this bearing moved
  /// the object different ways (a corner, where the face touched changes).
  double spread = 0.0;
};

class BearingResponse {
 public:
  static constexpr int kBins = 24;  ///< 15 deg apart: a box face spans two or more

  BearingResponse() { reset(BearingResponseConfig{}); }
  explicit BearingResponse(const BearingResponseConfig& c) { reset(c); }
  void reset(const BearingResponseConfig& c);

  /// One push from contact bearing `bearing` (rad, body frame) moved the
  /// object along `motion` (any length > 0, body frame) and turned it by
  /// `rotation` rad per metre. Non-finite or zero motion: ignored.
  void observe(double bearing, const Vec2& motion, double rotation);

  /// The model at bin `i` (its centre binBearing(i)).
  BearingPrediction atBin(int i) const;
  /// The model at any bearing: the nearer bins' answers blended linearly.
  BearingPrediction predict(double bearing) const;
  static double binBearing(int i);
  /// The forgotten number of pushes learned from, over all bins.
  double evidence() const { return n_; }

 private:
  BearingResponseConfig c_;
  std::array<double, kBins> w_{};     // evidence
  std::array<Vec2, kBins> m_{};       // sum of unit motion directions
  std::array<double, kBins> r_{};     // sum of rotations per metre
  double n_ = 0.0;
};

/// How the choice of bearing weighs its terms (BearingChoice below).
struct BearingChoiceConfig {
  double max_steer = 1.2;     ///< rad: bearings whose push line lies further off O->T are not chosen
  double lookahead = 0.5;     ///< m: the object's turn is predicted over this much travel
  double future_weight = 3.0; ///< the best match after that turn counts this many times the match now
  double explore = 0.3;       ///< cost (rad^2) of a bearing with the prior alone, falling with evidence
  double switch_cost = 0.1;   ///< cost (rad^2 per rad) of moving the robot round to another bearing
};

struct BearingChoice {
  double bearing = 0.0;  ///< rad, body frame: where to push from
  double error = 0.0;    ///< rad: the predicted motion's angle off the wanted direction now
  double future = 0.0;   ///< rad: the best achievable angle after the predicted turn
  double cost = 0.0;
};

/// Where to push from: the bearing whose predicted motion (rotated to the
/// world by the object's yaw) best matches `wanted` (world), plus the best
/// match any bearing achieves after the turn this one predicts over
/// `lookahead`, weighted by `future_weight` as it holds for the rest of the way (so when the object's easy direction lies across the way, a
/// bearing that turns it towards alignment wins over one that pushes it
/// sideways), plus the exploration and switching costs. Each bearing's
/// angle off `wanted` counts with its spread (err^2 + spread^2): a bin whose
/// pushes went different ways averages them into a direction that none of
/// them took. Candidates are the
/// bin centres whose push line (-bearing) lies within max_steer of
/// `wanted`; `current` is the robot's bearing now (body frame). Pure.
BearingChoice chooseBearing(const BearingResponse& model, double object_yaw, const Vec2& wanted, double current,
                            const BearingChoiceConfig& c);

}  // namespace cp::control
