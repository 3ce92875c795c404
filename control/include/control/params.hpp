#pragma once
// Every constant of the pushing skill. Each member's key, default, range,
// unit and meaning are declared once, in control/src/skill_param_table.cpp
// (the table in control/README.md is generated from it); a member added here
// needs its declaration there. The scene's `controller:` mapping sets any of
// them by its member name (loadSkillParams); the named controllers (`ours`,
// `no_adaptation`, ...) are presets over these defaults (skill_presets.hpp).
#include <algorithm>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/config.hpp"

namespace cp::control {

struct SkillParams {
  /// Every member at its declared default (skill_param_table.cpp).
  SkillParams();

  // --- Which controller the scene asks for (read by the app, passed to makeController).
  std::string type{};

  // --- Speed (Eq. 7)
  double v_max{};
  double v_min{};
  bool speed_modulation{};

  // --- Push activation psi_push, a Gaussian over alpha (Sec. V-A)
  double mu_alpha0{};
  double sigma_alpha0{};
  bool adaptation{};
  double prior_weight{};
  double gamma_prior_weight{};
  bool forget_prior{};
  double adapt_memory{};
  double sigma_alpha_min{};
  double sigma_alpha_max{};
  double adapt_min_displacement{};
  double gamma_outlier{};

  // --- Compensation (Eq. 6)
  bool compensation{};

  // --- Heading (not in the paper) and limits
  double heading_gain{};
  double max_yaw_rate{};

  // --- Target point (Eq. 1-2)
  double zeta_override{};
  double max_lookahead{};
  double lookahead_distance{};
  double target_margin{};
  bool least_violation_fallback{};
  double fallback_max_excess{};
  double target_hold_excess{};
  double fallback_lookahead{};
  double fit_fallback_range{};
  double fit_reserve{};
  double fit_max_miss{};
  double target_min_d_max{};
  double target_object_reserve{};

  // --- State machine
  double goal_tolerance{};
  double done_margin{};
  double approach_distance{};
  double timeout{};
  double no_progress_window{};
  double no_progress_min{};
  double object_lost_timeout{};

  // --- Improvements beyond the paper ([ours], all off in `paper`)
  bool approach_behind{};
  double relocate_clearance{};
  double corridor_guard{};
  double corridor_guard_room{};
  double corridor_guard_min_angle{};
  bool corridor_start_room{};
  double done_stall_time{};
  bool orbit_flip{};
  double stall_flip_time{};
  double stall_fit_time{};
  double stall_room_time{};
  double push_align_gain{};
  double push_align_max_slip{};
  double push_align_narrow_gain{};
  double push_steer_gain{};
  double push_steer_max{};
  double push_steer_alpha{};
  double push_yaw_steer_gain{};
  double push_yaw_steer_max{};
  double push_yaw_window{};
  double response_turn_ratio{};
  bool response_rail_gate{};
  double response_memory{};
  double response_prior_weight{};
  double goal_slowdown_distance{};
  double goal_slowdown_min_speed{};
  double dipole_gain{};

  // --- The authors' published implementation (read by the `authors` controller only).
  double authors_prior_count{};
  bool authors_sigma_is_variance{};
  bool authors_sigma_reset{};
  double authors_alpha_gate{};
  double authors_approach_only{};
  double authors_compensation_cap{};
  double authors_v_floor{};
  bool authors_target_hold{};
  double authors_start_lookahead{};
  double authors_gamma_min_step{};
  bool authors_gamma_abs{};
  double authors_heading_kp{};
  double authors_heading_kd{};
  double authors_max_yaw_rate{};
  double authors_heading_pause{};
  double authors_curve_robot_term{};

  /// Not a parameter: the keys loadSkillParams found in the scene. A named
  /// controller's preset sets every other key it lists (applyPreset).
  std::vector<std::string> explicit_keys;
  /// The scene's `controller:` mapping set `key` (it keeps the scene's value).
  bool isExplicit(const std::string& key) const {
    return std::find(explicit_keys.begin(), explicit_keys.end(), key) != explicit_keys.end();
  }
};

/// The controller a scene runs when its `controller:` mapping names no `type`:
/// the product's, `ours` (the declared default `paper` is the method as published).
inline constexpr const char* kSceneController = "ours";

/// Reads the scene's `controller:` mapping. Every key is optional (its
/// declared default); the keys present are listed in explicit_keys. An
/// unknown key (with the nearest declared one), a value of the wrong type or
/// out of its declared range throws cp::InputError naming the file and the key.
SkillParams loadSkillParams(const cp::YamlReader& controller_node);

/// Throws cp::InputError (naming `where` and the key) when a value is outside
/// its declared range or two keys disagree (v_min <= v_max, ...).
void validate(const SkillParams& p, const std::string& where = "controller");

}  // namespace cp::control
