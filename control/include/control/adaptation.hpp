#pragma once
// Online adaptation of the push activation (Sec. V-A) and of the expected
// object motion error mu_gamma (Sec. V-B).
//
// Both are weighted statistics with a prior worth a number of pseudo-
// observations (so one noisy step cannot collapse the Gaussian) and
// exponential forgetting (so sigma_alpha can shrink and grow again, Fig. 7).
// alpha is handled as its deviation from pi, where all useful pushing angles
// lie, so the statistics never straddle the (-pi, pi] wrap.
#include "control/params.hpp"

namespace cp::control {

/// psi_push(alpha) = exp(-(alpha - mu)^2 / (2 sigma^2)), the angle difference wrapped.
double pushActivation(double alpha, double mu_alpha, double sigma_alpha);

class AlphaGaussian {
 public:
  AlphaGaussian() = default;
  explicit AlphaGaussian(const SkillParams& p) { reset(p); }
  void reset(const SkillParams& p);
  /// An alpha that produced an improvement (|gamma| decreased).
  void observe(double alpha);
  double mu() const { return mu_; }
  double sigma() const { return sigma_; }
  double activation(double alpha) const { return pushActivation(alpha, mu_, sigma_); }
  double weight() const { return w_; }

 private:
  void recompute();
  double prior_mu_dev_ = 0.0, prior_var_ = 1.0, prior_w_ = 0.0;
  bool forget_prior_ = false;
  double forget_ = 1.0, sigma_min_ = 0.0, sigma_max_ = 1e9;
  double w_ = 0.0, s1_ = 0.0, s2_ = 0.0;  // forgotten sums of weights, deviations, squares
  double mu_ = kPi, sigma_ = kPi / 3.0;
};

class GammaMean {
 public:
  GammaMean() = default;
  explicit GammaMean(const SkillParams& p) { reset(p); }
  void reset(const SkillParams& p);
  void observe(double gamma);
  double mu() const { return mu_; }

 private:
  double prior_w_ = 0.0, forget_ = 1.0, w_ = 0.0, s1_ = 0.0, mu_ = 0.0;
  bool forget_prior_ = false;
};

}  // namespace cp::control
