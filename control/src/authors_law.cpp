#include "control/authors_law.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

namespace {
double bearing(const Vec2& from, const Vec2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }
}  // namespace

double authorsAlpha(const Vec2& robot, const Vec2& object, const Vec2& target) {
  double a = bearing(object, robot) - bearing(object, target);  // in (-2 pi, 2 pi)
  if (a < 0.0) a += 2.0 * kPi;
  return a;
}

double authorsGamma(const Vec2& object_prev, const Vec2& target_prev, const Vec2& object_now, bool absolute) {
  const double g = bearing(object_prev, target_prev) - bearing(object_prev, object_now);
  return absolute ? std::abs(g) : g;
}

bool authorsImproved(double gamma, double gamma_old, bool absolute) {
  return absolute ? gamma - gamma_old < 0.0 : gamma - gamma_old < -0.01;
}

void AuthorsAlphaStats::reset(double mu0, double sigma0, double prior_count, bool sigma_is_variance,
                              bool reset_rule) {
  mu_ = mu0 < 0.0 ? mu0 + 2.0 * kPi : mu0;
  variance_ = sigma_is_variance;
  // The code's sigma_alpha starts at sigma0 and is used as the width; as a
  // standard deviation the same width needs sigma0^2 stored.
  s_ = variance_ ? sigma0 : sigma0 * sigma0;
  n_ = prior_count;
  reset_rule_ = reset_rule;
}

void AuthorsAlphaStats::observe(double alpha) {
  if (!std::isfinite(alpha)) return;
  n_ += 1.0;
  const double mu_old = mu_;
  mu_ += (alpha - mu_) / n_;
  s_ = ((n_ - 1.0) * s_ + (alpha - mu_old) * (alpha - mu_)) / n_;
  if (reset_rule_) {
    if (width() < kPi / 6.0) s_ = variance_ ? kPi / 3.0 : (kPi / 3.0) * (kPi / 3.0);
    if (std::abs(mu_) < kPi / 2.0 || std::abs(mu_) > 1.5 * kPi) mu_ = kPi;
  }
}

double AuthorsAlphaStats::width() const { return variance_ ? s_ : std::sqrt(std::max(0.0, s_)); }

AuthorsActivation authorsActivation(double alpha, double mu, double width, double centre_distance,
                                    double approach_only, double gate) {
  AuthorsActivation a;
  const double d = alpha - mu;
  double g = std::exp(-d * d / (2.0 * width * width));
  if (!std::isfinite(g)) g = 1.0;  // as the code's getGaussianVal (a zero width)
  a.push = g;
  a.relocate = 1.0 - g;
  if (approach_only > 0.0 && centre_distance > approach_only) {
    a.push = 1.0;
    a.relocate = 0.0;
    a.compensate = false;
    a.approaching = true;
  } else if (std::abs(alpha - kPi) > gate) {
    a.push = 0.0;
  }
  return a;
}

Vec2 authorsCompensation(double gamma, double mu_gamma, double psi_push, double psi_relocate, double cap) {
  const Vec2 v = -psi_push * (mu_gamma - gamma) * Vec2(std::sin(gamma), std::cos(gamma));
  if (!(cap > 0.0) || v.norm() > cap || psi_relocate == 0.0) return Vec2::Zero();
  return v;
}

double authorsSpeed(double v_max, double mu_gamma, double floor) {
  return std::max(std::min(floor, v_max), v_max / (1.0 + std::abs(mu_gamma)));
}

AuthorsHeading::Command AuthorsHeading::step(double error, double dt, double kp, double kd, double max_rate,
                                             double pause) {
  Command c;
  const double derivative = have_prev_ && dt > 0.0 ? (error - prev_) / dt : 0.0;
  prev_ = error;
  have_prev_ = true;
  c.wz = std::clamp(kp * error + kd * derivative, -max_rate, max_rate);
  c.pause = error > pause;
  return c;
}

}  // namespace cp::control
