#include "control/params.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"

namespace cp::control {

namespace {

// Visits every member with its YAML key, so reading, validation and the list
// of known keys cannot drift apart.
template <typename F>
void forEachField(SkillParams& p, F&& f) {
  f("type", p.type);
  f("v_max", p.v_max);
  f("v_min", p.v_min);
  f("speed_modulation", p.speed_modulation);
  f("mu_alpha0", p.mu_alpha0);
  f("sigma_alpha0", p.sigma_alpha0);
  f("adaptation", p.adaptation);
  f("prior_weight", p.prior_weight);
  f("gamma_prior_weight", p.gamma_prior_weight);
  f("forget_prior", p.forget_prior);
  f("adapt_memory", p.adapt_memory);
  f("sigma_alpha_min", p.sigma_alpha_min);
  f("sigma_alpha_max", p.sigma_alpha_max);
  f("adapt_min_displacement", p.adapt_min_displacement);
  f("gamma_outlier", p.gamma_outlier);
  f("compensation", p.compensation);
  f("heading_gain", p.heading_gain);
  f("max_yaw_rate", p.max_yaw_rate);
  f("zeta_override", p.zeta_override);
  f("max_lookahead", p.max_lookahead);
  f("lookahead_distance", p.lookahead_distance);
  f("target_margin", p.target_margin);
  f("least_violation_fallback", p.least_violation_fallback);
  f("fallback_max_excess", p.fallback_max_excess);
  f("target_hold_excess", p.target_hold_excess);
  f("fallback_lookahead", p.fallback_lookahead);
  f("fit_fallback_range", p.fit_fallback_range);
  f("fit_reserve", p.fit_reserve);
  f("fit_max_miss", p.fit_max_miss);
  f("target_min_d_max", p.target_min_d_max);
  f("goal_tolerance", p.goal_tolerance);
  f("approach_distance", p.approach_distance);
  f("timeout", p.timeout);
  f("no_progress_window", p.no_progress_window);
  f("no_progress_min", p.no_progress_min);
  f("object_lost_timeout", p.object_lost_timeout);
  f("approach_behind", p.approach_behind);
  f("relocate_clearance", p.relocate_clearance);
  f("corridor_guard", p.corridor_guard);
  f("orbit_flip", p.orbit_flip);
  f("stall_flip_time", p.stall_flip_time);
  f("done_margin", p.done_margin);
  f("push_align_gain", p.push_align_gain);
  f("push_align_max_slip", p.push_align_max_slip);
  f("push_align_narrow_gain", p.push_align_narrow_gain);
  f("push_steer_gain", p.push_steer_gain);
  f("push_steer_max", p.push_steer_max);
  f("push_steer_alpha", p.push_steer_alpha);
  f("push_yaw_steer_gain", p.push_yaw_steer_gain);
  f("push_yaw_steer_max", p.push_yaw_steer_max);
  f("push_yaw_window", p.push_yaw_window);
  f("response_max_offset", p.response_max_offset);
  f("response_turn_distance", p.response_turn_distance);
  f("response_turn_ratio", p.response_turn_ratio);
  f("response_rail_gate", p.response_rail_gate);
  f("response_turn_max", p.response_turn_max);
  f("response_rotation_prior", p.response_rotation_prior);
  f("response_memory", p.response_memory);
  f("response_prior_weight", p.response_prior_weight);
  f("goal_slowdown_distance", p.goal_slowdown_distance);
  f("goal_slowdown_min_speed", p.goal_slowdown_min_speed);
  f("dipole_gain", p.dipole_gain);
  f("authors_prior_count", p.authors_prior_count);
  f("authors_sigma_is_variance", p.authors_sigma_is_variance);
  f("authors_sigma_reset", p.authors_sigma_reset);
  f("authors_alpha_gate", p.authors_alpha_gate);
  f("authors_approach_only", p.authors_approach_only);
  f("authors_compensation_cap", p.authors_compensation_cap);
  f("authors_v_floor", p.authors_v_floor);
  f("authors_target_hold", p.authors_target_hold);
  f("authors_start_lookahead", p.authors_start_lookahead);
  f("authors_gamma_min_step", p.authors_gamma_min_step);
  f("authors_gamma_abs", p.authors_gamma_abs);
  f("authors_heading_kp", p.authors_heading_kp);
  f("authors_heading_kd", p.authors_heading_kd);
  f("authors_max_yaw_rate", p.authors_max_yaw_rate);
  f("authors_heading_pause", p.authors_heading_pause);
  f("authors_curve_robot_term", p.authors_curve_robot_term);
}

std::string knownKeys() {
  SkillParams p;
  std::string out;
  forEachField(p, [&](const char* key, auto&) { out += (out.empty() ? "" : ", ") + std::string(key); });
  return out;
}

void fail(const std::string& where, const std::string& key, const std::string& why, double v) {
  std::ostringstream os;
  // where is "file: controller" (append ".key") or "file: " (append "key").
  const bool open = where.size() >= 2 && where.compare(where.size() - 2, 2, ": ") == 0;
  os << where << (open ? "" : ".") << key << ": " << why << " (got " << v << ")";
  throw InputError(os.str());
}

}  // namespace

void validate(const SkillParams& p, const std::string& where) {
  // Each number with its range, declared here once: (0, hi] or [0, hi]. The
  // upper bounds are far beyond any tuning (the Robotino's 1 m/s, a day of
  // timeout, 100 m of look-ahead) but keep a typo such as 1e308 out, which
  // would otherwise "deliver" at once (a goal tolerance) or never end.
  auto positive = [&](const char* key, double v, double hi) {
    if (!(v > 0.0 && v <= hi)) {
      std::ostringstream why;
      why << "must be in (0, " << hi << "]";
      fail(where, key, why.str(), v);
    }
  };
  auto nonNegative = [&](const char* key, double v, double hi) {
    if (!(v >= 0.0 && v <= hi)) {
      std::ostringstream why;
      why << "must be in [0, " << hi << "]";
      fail(where, key, why.str(), v);
    }
  };
  constexpr double kDay = 86400.0;  // s
  {
    const auto names = controllerNames();
    if (std::find(names.begin(), names.end(), p.type) == names.end()) {
      std::string valid;
      for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
      const bool open = where.size() >= 2 && where.compare(where.size() - 2, 2, ": ") == 0;
      throw InputError(where + (open ? "" : ".") + "type: unknown controller '" + p.type + "' (valid: " + valid + ")");
    }
  }
  positive("v_max", p.v_max, 1.0);
  nonNegative("v_min", p.v_min, 1.0);
  if (p.v_min > p.v_max) fail(where, "v_min", "must not exceed v_max", p.v_min);
  if (!(std::abs(p.mu_alpha0) <= 10.0)) fail(where, "mu_alpha0", "must be in [-10, 10] rad", p.mu_alpha0);
  positive("sigma_alpha0", p.sigma_alpha0, 10.0);
  nonNegative("prior_weight", p.prior_weight, 1e4);
  nonNegative("gamma_prior_weight", p.gamma_prior_weight, 1e4);
  if (!(p.adapt_memory >= 1.0 && p.adapt_memory <= 1e6)) fail(where, "adapt_memory", "must be in [1, 1e6]", p.adapt_memory);
  positive("sigma_alpha_min", p.sigma_alpha_min, 10.0);
  positive("sigma_alpha_max", p.sigma_alpha_max, 10.0);
  if (p.sigma_alpha_min > p.sigma_alpha_max)
    fail(where, "sigma_alpha_min", "must not exceed sigma_alpha_max", p.sigma_alpha_min);
  positive("adapt_min_displacement", p.adapt_min_displacement, 10.0);
  positive("gamma_outlier", p.gamma_outlier, 10.0);
  nonNegative("heading_gain", p.heading_gain, 100.0);
  nonNegative("max_yaw_rate", p.max_yaw_rate, 10.0);
  nonNegative("zeta_override", p.zeta_override, 1.0);
  if (p.zeta_override > 1.0) fail(where, "zeta_override", "must be <= 1 (0 = from the corridor)", p.zeta_override);
  positive("max_lookahead", p.max_lookahead, 100.0);
  positive("lookahead_distance", p.lookahead_distance, 100.0);
  nonNegative("target_margin", p.target_margin, 10.0);
  positive("goal_tolerance", p.goal_tolerance, 2.0);
  nonNegative("approach_distance", p.approach_distance, 10.0);
  positive("timeout", p.timeout, kDay);
  positive("no_progress_window", p.no_progress_window, kDay);
  nonNegative("no_progress_min", p.no_progress_min, 100.0);
  positive("object_lost_timeout", p.object_lost_timeout, kDay);
  nonNegative("relocate_clearance", p.relocate_clearance, 10.0);
  nonNegative("corridor_guard", p.corridor_guard, 10.0);
  nonNegative("stall_flip_time", p.stall_flip_time, kDay);
  nonNegative("fallback_max_excess", p.fallback_max_excess, 10.0);
  nonNegative("target_hold_excess", p.target_hold_excess, 10.0);
  nonNegative("fallback_lookahead", p.fallback_lookahead, 100.0);
  if (!(p.fit_fallback_range >= 0.0 && p.fit_fallback_range <= 1e3))
    fail(where, "fit_fallback_range", "must be in [0, 1000]", p.fit_fallback_range);
  if (!(p.fit_reserve >= 0.0 && p.fit_reserve <= 0.3)) fail(where, "fit_reserve", "must be in [0, 0.3]", p.fit_reserve);
  if (!(p.fit_max_miss >= 0.0 && p.fit_max_miss <= 0.3)) fail(where, "fit_max_miss", "must be in [0, 0.3]", p.fit_max_miss);
  if (!(p.target_min_d_max >= 0.0 && p.target_min_d_max <= 0.5))
    fail(where, "target_min_d_max", "must be in [0, 0.5]", p.target_min_d_max);
  if (!(p.push_align_gain >= 0.0 && p.push_align_gain <= 10.0))
    fail(where, "push_align_gain", "must be in [0, 10]", p.push_align_gain);
  if (!(p.push_align_max_slip >= 0.0 && p.push_align_max_slip <= kPi))
    fail(where, "push_align_max_slip", "must be in [0, pi]", p.push_align_max_slip);
  if (!(p.push_align_narrow_gain >= 0.0 && p.push_align_narrow_gain <= 10.0))
    fail(where, "push_align_narrow_gain", "must be in [0, 10]", p.push_align_narrow_gain);
  if (!(p.push_steer_gain >= 0.0 && p.push_steer_gain <= 2.0))
    fail(where, "push_steer_gain", "must be in [0, 2]", p.push_steer_gain);
  if (!(p.push_steer_max >= 0.0 && p.push_steer_max <= kPi / 2.0))
    fail(where, "push_steer_max", "must be in [0, pi/2]", p.push_steer_max);
  if (!(p.push_steer_alpha >= 0.0 && p.push_steer_alpha <= kPi))
    fail(where, "push_steer_alpha", "must be in [0, pi]", p.push_steer_alpha);
  if (!(p.push_yaw_steer_gain >= 0.0 && p.push_yaw_steer_gain <= 5.0))
    fail(where, "push_yaw_steer_gain", "must be in [0, 5]", p.push_yaw_steer_gain);
  if (!(p.push_yaw_steer_max >= 0.0 && p.push_yaw_steer_max <= 3.0))
    fail(where, "push_yaw_steer_max", "must be in [0, 3]", p.push_yaw_steer_max);
  if (!(p.push_yaw_window >= 0.0 && p.push_yaw_window <= kPi))
    fail(where, "push_yaw_window", "must be in [0, pi]", p.push_yaw_window);
  if (!(p.response_max_offset >= 0.0 && p.response_max_offset <= kPi / 2.0))
    fail(where, "response_max_offset", "must be in [0, pi/2]", p.response_max_offset);
  nonNegative("response_turn_distance", p.response_turn_distance, 10.0);
  if (!(p.response_turn_max >= 0.0 && p.response_turn_max <= kPi / 2.0))
    fail(where, "response_turn_max", "must be in [0, pi/2]", p.response_turn_max);
  if (!(std::abs(p.response_rotation_prior) <= 100.0))
    fail(where, "response_rotation_prior", "must be in [-100, 100]", p.response_rotation_prior);
  if (!(p.response_turn_ratio >= 0.0 && p.response_turn_ratio <= 1.0))
    fail(where, "response_turn_ratio", "must be in [0, 1]", p.response_turn_ratio);
  if (!(p.response_memory >= 1.0 && p.response_memory <= 1e4))
    fail(where, "response_memory", "must be in [1, 10000]", p.response_memory);
  nonNegative("response_prior_weight", p.response_prior_weight, 1e4);
  nonNegative("goal_slowdown_distance", p.goal_slowdown_distance, 100.0);
  if (!(p.goal_slowdown_min_speed >= 0.0 && p.goal_slowdown_min_speed <= p.v_max))
    fail(where, "goal_slowdown_min_speed", "must be in [0, v_max]", p.goal_slowdown_min_speed);
  nonNegative("done_margin", p.done_margin, 2.0);
  if (p.done_margin >= p.goal_tolerance) fail(where, "done_margin", "must be < goal_tolerance", p.done_margin);
  positive("dipole_gain", p.dipole_gain, 100.0);
  if (!(p.authors_prior_count >= 1.0 && p.authors_prior_count <= 1e4))
    fail(where, "authors_prior_count", "must be in [1, 10000]", p.authors_prior_count);
  if (!(p.authors_alpha_gate >= 0.0 && p.authors_alpha_gate <= kPi))
    fail(where, "authors_alpha_gate", "must be in [0, pi]", p.authors_alpha_gate);
  nonNegative("authors_approach_only", p.authors_approach_only, 10.0);
  nonNegative("authors_compensation_cap", p.authors_compensation_cap, 10.0);
  nonNegative("authors_v_floor", p.authors_v_floor, 1.0);
  positive("authors_start_lookahead", p.authors_start_lookahead, 100.0);
  nonNegative("authors_gamma_min_step", p.authors_gamma_min_step, 10.0);
  nonNegative("authors_heading_kp", p.authors_heading_kp, 100.0);
  nonNegative("authors_heading_kd", p.authors_heading_kd, 100.0);
  positive("authors_max_yaw_rate", p.authors_max_yaw_rate, 10.0);
  positive("authors_heading_pause", p.authors_heading_pause, kDay);
  if (!(p.authors_curve_robot_term >= 1.0 && p.authors_curve_robot_term <= 2.0))
    fail(where, "authors_curve_robot_term", "must be in [1, 2]", p.authors_curve_robot_term);
}

SkillParams loadSkillParams(const cp::YamlReader& node) {
  SkillParams p;
  const YAML::Node& n = node.node();
  if (n && n.IsMap()) {
    std::set<std::string> known;
    forEachField(p, [&](const char* key, auto&) { known.insert(key); });
    for (auto it = n.begin(); it != n.end(); ++it) {
      // A mapping or list used as a key (found by fuzz/skill_params) is bad input, not a crash.
      if (!it->first.IsScalar()) {
        std::string where = node.where("");
        if (!where.empty() && where.back() == '.') where.pop_back();
        throw InputError(where + ": keys must be plain names");
      }
      const std::string key = it->first.as<std::string>();
      if (!known.count(key)) node.fail(key, "unknown controller parameter (known: " + knownKeys() + ")");
    }
  }
  forEachField(p, [&](const char* key, auto& member) {
    using T = std::decay_t<decltype(member)>;
    if (!node.has(key)) return;
    member = node.get<T>(key, member);
    p.explicit_keys.push_back(key);
  });
  // Name the file in range errors too: "scene.yaml: controller.v_max: ...".
  std::string where = node.where("");
  if (!where.empty() && where.back() == '.') where.pop_back();
  validate(p, where);
  return p;
}

}  // namespace cp::control
