#pragma once
// The authors' published implementation of the skill (squirrel_manipulation,
// DynamicPush.cpp), reimplemented from its behaviour: each way it departs from
// the paper's text is one small pure function here (tested alone,
// tests/control/test_authors_law.cpp) and combined in AuthorsPushController.
// Files and commits: control/README.md ("The authors' implementation").
//
// Angles follow that code: alpha in [0, 2 pi) (pi = robot behind the object),
// so its statistics never cross the wrap where pushing happens.
#include "core/geometry.hpp"

namespace cp::control {

/// alpha = angle from O->T to O->R, counter-clockwise, in [0, 2 pi).
double authorsAlpha(const Vec2& robot, const Vec2& object, const Vec2& target);

/// gamma between two ticks: direction O_prev->T_prev minus direction
/// O_prev->O_now (atan2 values, not wrapped, as in the code); its absolute
/// value when `absolute` (the version with the paper's naming).
double authorsGamma(const Vec2& object_prev, const Vec2& target_prev, const Vec2& object_now, bool absolute);

/// Did the push improve? |gamma| (absolute) dropped at all; signed: dropped by more than 0.01 rad.
bool authorsImproved(double gamma, double gamma_old, bool absolute);

/// The push Gaussian's statistics: a running (Welford) mean and variance of
/// the alphas after which the motion improved, with the initial (mu0, sigma0)
/// counted as `prior_count` samples. The stored "sigma" starts at sigma0 and
/// is updated as a variance; `sigma_is_variance` uses that value directly as
/// the Gaussian's width (what the code does), otherwise its square root.
/// `reset_rule`: a width below pi/6 goes back to pi/3, a mean outside
/// (pi/2, 3 pi/2) back to pi.
class AuthorsAlphaStats {
 public:
  void reset(double mu0, double sigma0, double prior_count, bool sigma_is_variance, bool reset_rule);
  void observe(double alpha);
  double mu() const { return mu_; }
  double width() const;  ///< the Gaussian's width as the controller uses it
  double count() const { return n_; }

 private:
  double mu_ = 0.0, s_ = 0.0, n_ = 1.0;  // s_: the running value the code calls sigma_alpha
  bool variance_ = true, reset_rule_ = false;
};

/// mu_gamma: the plain running mean of every gamma, starting from 0 worth one sample.
class AuthorsGammaMean {
 public:
  void reset() { mu_ = 0.0, n_ = 1.0; }
  void observe(double gamma) { n_ += 1.0, mu_ += (gamma - mu_) / n_; }
  double mu() const { return mu_; }

 private:
  double mu_ = 0.0, n_ = 1.0;
};

struct AuthorsActivation {
  double push = 0.0;      ///< psi_push
  double relocate = 0.0;  ///< psi_relocate
  bool compensate = true; ///< Eq. 6 allowed this tick
  bool approaching = false;  ///< far from the object: approach only
};

/// psi_push = Gaussian(alpha; mu, width), psi_relocate = 1 - that Gaussian;
/// beyond `approach_only` (centre distance, 0 = off) only the approach acts
/// (psi_push 1, psi_relocate 0, no Eq. 6); otherwise psi_push is 0 beyond
/// |alpha - pi| > gate (psi_relocate keeps its value).
AuthorsActivation authorsActivation(double alpha, double mu, double width, double centre_distance,
                                    double approach_only, double gate);

/// Eq. 6 weighted by psi_push, in the object frame: -psi [sin g, cos g] (mu_gamma - g);
/// zero when its norm exceeds `cap`, when cap <= 0 (off), or when psi_relocate is 0.
Vec2 authorsCompensation(double gamma, double mu_gamma, double psi_push, double psi_relocate, double cap);

/// Eq. 7 with a floor: max(min(floor, v_max), v_max / (1 + |mu_gamma|)).
double authorsSpeed(double v_max, double mu_gamma, double floor);

/// The heading loop: a PD on the bearing of the object minus the yaw; while
/// that (signed) error exceeds `pause`, translation stops.
class AuthorsHeading {
 public:
  struct Command {
    double wz = 0.0;
    bool pause = false;
  };
  void reset() { have_prev_ = false; }
  Command step(double error, double dt, double kp, double kd, double max_rate, double pause);

 private:
  bool have_prev_ = false;
  double prev_ = 0.0;
};

}  // namespace cp::control
