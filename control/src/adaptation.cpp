#include "control/adaptation.hpp"

#include <algorithm>
#include <cmath>

namespace cp::control {

double pushActivation(double alpha, double mu_alpha, double sigma_alpha) {
  const double d = angleDiff(alpha, mu_alpha);
  return std::exp(-d * d / (2.0 * sigma_alpha * sigma_alpha));
}

void AlphaGaussian::reset(const SkillParams& p) {
  prior_mu_dev_ = angleDiff(p.mu_alpha0, kPi);
  prior_var_ = p.sigma_alpha0 * p.sigma_alpha0;
  prior_w_ = p.prior_weight;
  forget_prior_ = p.forget_prior;
  forget_ = 1.0 - 1.0 / p.adapt_memory;
  sigma_min_ = p.sigma_alpha_min;
  sigma_max_ = p.sigma_alpha_max;
  w_ = s1_ = s2_ = 0.0;
  recompute();
}

void AlphaGaussian::observe(double alpha) {
  if (!std::isfinite(alpha)) return;
  const double dev = angleDiff(alpha, kPi);
  if (forget_prior_) prior_w_ *= forget_;
  w_ = forget_ * w_ + 1.0;
  s1_ = forget_ * s1_ + dev;
  s2_ = forget_ * s2_ + dev * dev;
  recompute();
}

void AlphaGaussian::recompute() {
  const double w = prior_w_ + w_;
  if (!(w > 0.0)) {
    mu_ = wrapAngle(kPi + prior_mu_dev_);
    sigma_ = std::clamp(std::sqrt(prior_var_), sigma_min_, sigma_max_);
    return;
  }
  const double mean = (prior_w_ * prior_mu_dev_ + s1_) / w;
  // Pooled second moment about the mean: the prior contributes its variance
  // plus its offset from the mean, the data their scatter.
  const double second = prior_w_ * (prior_var_ + prior_mu_dev_ * prior_mu_dev_) + s2_;
  const double var = std::max(0.0, second / w - mean * mean);
  mu_ = wrapAngle(kPi + mean);
  sigma_ = std::clamp(std::sqrt(var), sigma_min_, sigma_max_);
}

void GammaMean::reset(const SkillParams& p) {
  prior_w_ = p.gamma_prior_weight;
  forget_prior_ = p.forget_prior;
  forget_ = 1.0 - 1.0 / p.adapt_memory;
  w_ = s1_ = mu_ = 0.0;
}

void GammaMean::observe(double gamma) {
  if (!std::isfinite(gamma)) return;
  if (forget_prior_) prior_w_ *= forget_;
  w_ = forget_ * w_ + 1.0;
  s1_ = forget_ * s1_ + gamma;
  const double w = prior_w_ + w_;
  mu_ = w > 0.0 ? s1_ / w : 0.0;
}

}  // namespace cp::control
