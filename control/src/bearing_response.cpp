#include "control/bearing_response.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

namespace {
Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }
double heading(const Vec2& v) { return std::atan2(v.y(), v.x()); }
constexpr double kBinWidth = 2.0 * kPi / BearingResponse::kBins;
}  // namespace

void BearingResponse::reset(const BearingResponseConfig& c) {
  c_ = c;
  w_.fill(0.0);
  m_.fill(Vec2::Zero());
  r_.fill(0.0);
  n_ = 0.0;
}

double BearingResponse::binBearing(int i) { return wrapAngle(i * kBinWidth); }

void BearingResponse::observe(double bearing, const Vec2& motion, double rotation) {
  const double nd = motion.norm();
  if (!std::isfinite(bearing) || !std::isfinite(rotation) || !(nd > 1e-12) || !std::isfinite(nd)) return;
  const Vec2 d = motion / nd;
  const double inv_mem = c_.memory > 1.0 ? 1.0 / c_.memory : 1.0;
  const double inv_2w2 = 0.5 / (c_.width * c_.width);
  for (int i = 0; i < kBins; ++i) {
    const double off = angleDiff(binBearing(i), bearing);
    const double k = std::exp(-off * off * inv_2w2);
    const double keep = 1.0 - std::min(1.0, k * inv_mem);
    w_[i] = keep * w_[i] + k;
    m_[i] = keep * m_[i] + k * d;
    r_[i] = keep * r_[i] + k * rotation;
  }
  n_ = (1.0 - inv_mem) * n_ + 1.0;
}

BearingPrediction BearingResponse::atBin(int i) const {
  i = ((i % kBins) + kBins) % kBins;
  BearingPrediction p;
  const Vec2 sum = c_.prior_weight * unit(binBearing(i) + kPi) + m_[i];
  p.direction = sum.norm() > 1e-12 ? Vec2(sum.normalized()) : unit(binBearing(i) + kPi);
  const double w = c_.prior_weight + w_[i];
  p.rotation = w > 1e-12 ? r_[i] / w : 0.0;
  p.evidence = w_[i];
  // The mean resultant length of the learned unit motions: 1 when they all agree.
  const double resultant = w_[i] > 1e-9 ? std::min(1.0, m_[i].norm() / w_[i]) : 1.0;
  p.spread = std::sqrt(-2.0 * std::log(std::max(resultant, 1e-6)));
  return p;
}

BearingPrediction BearingResponse::predict(double bearing) const {
  if (!std::isfinite(bearing)) return atBin(0);
  double x = wrapAngle(bearing) / kBinWidth;
  if (x < 0.0) x += kBins;
  const int i0 = static_cast<int>(std::floor(x)) % kBins;
  const double f = x - std::floor(x);
  const BearingPrediction a = atBin(i0), b = atBin(i0 + 1);
  BearingPrediction p;
  const Vec2 dir = (1.0 - f) * a.direction + f * b.direction;
  p.direction = dir.norm() > 1e-12 ? Vec2(dir.normalized()) : unit(bearing + kPi);
  p.rotation = (1.0 - f) * a.rotation + f * b.rotation;
  p.evidence = (1.0 - f) * a.evidence + f * b.evidence;
  p.spread = (1.0 - f) * a.spread + f * b.spread;
  return p;
}

BearingChoice chooseBearing(const BearingResponse& model, double object_yaw, const Vec2& wanted, double current,
                            const BearingChoiceConfig& c) {
  constexpr int n = BearingResponse::kBins;
  const double goal = heading(wanted);
  std::array<double, n> dir{};    // rad, world: each bin's predicted motion
  std::array<bool, n> allowed{};
  std::array<BearingPrediction, n> pred{};
  for (int i = 0; i < n; ++i) {
    pred[i] = model.atBin(i);
    dir[i] = object_yaw + heading(pred[i].direction);
    // The push line from bearing b runs along b + pi (world: + the yaw).
    allowed[i] = std::abs(angleDiff(BearingResponse::binBearing(i) + kPi + object_yaw, goal)) <= c.max_steer;
  }
  BearingChoice best;
  best.cost = 1e300;
  best.bearing = wrapAngle(goal + kPi - object_yaw);  // behind the object, if nothing is allowed
  int best_bin = -1;
  for (int i = 0; i < n; ++i) {
    if (!allowed[i]) continue;
    const double err = std::abs(angleDiff(dir[i], goal));
    const double spread2 = pred[i].spread * pred[i].spread;
    // After this push has turned the object by rotation x lookahead, every
    // bearing's predicted motion is turned with it: the best of them then.
    const double turn = pred[i].rotation * c.lookahead;
    // (The bearings allowed then are those allowed at the turned yaw.)
    double future = kPi;
    for (int k = 0; k < n; ++k)
      if (std::abs(angleDiff(BearingResponse::binBearing(k) + kPi + object_yaw + turn, goal)) <= c.max_steer)
        future = std::min(future, std::hypot(angleDiff(dir[k] + turn, goal), pred[k].spread));
    const double cost = err * err + spread2 + c.future_weight * future * future + c.explore / (1.0 + pred[i].evidence) +
                        c.switch_cost * std::abs(angleDiff(BearingResponse::binBearing(i), current));
    if (cost < best.cost) best = BearingChoice{BearingResponse::binBearing(i), err, future, cost};
    if (cost <= best.cost) best_bin = i;
  }
  if (best_bin < 0) return best;
  // Between the bins: the chosen bin's motion is turned onto `wanted` by
  // moving the bearing by the error over the model's local slope (how far
  // the motion turns per radian of bearing: 1 for the isotropic prior, near
  // 0 along one face of a rail, where moving does not help), within half a
  // bin. Without it a push straight from behind would be up to 7.5 deg off.
  const double a_prev = dir[(best_bin + n - 1) % n], a_next = dir[(best_bin + 1) % n];
  const double slope = angleDiff(a_next, a_prev) / (2.0 * kBinWidth);
  if (slope > 0.2) {
    const double shift = std::clamp(angleDiff(goal, dir[best_bin]) / slope, -0.5 * kBinWidth, 0.5 * kBinWidth);
    best.bearing = wrapAngle(best.bearing + shift);
  }
  return best;
}

}  // namespace cp::control
