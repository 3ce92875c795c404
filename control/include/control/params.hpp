#pragma once
// Every constant of the pushing skill, with the paper's value (or our
// choice where the paper is silent) as default. The scene's `controller:` mapping sets any of them by
// its member name; see loadSkillParams().
//
// Parameters marked [paper] are the paper's (Krivic, Ugur, Piater, Sec. IV-V).
// Parameters marked [design] are our choices where the paper is
// silent (docs/architecture.md, "Choices the paper leaves open"). Parameters marked [ours] are improvements beyond the paper; their
// defaults leave the paper's method unchanged (the `paper` controller), and
// the `ours` controller switches them on (controller_factory.hpp).
#include <algorithm>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/config.hpp"

namespace cp::control {

struct SkillParams {
  // --- Which controller the scene asks for (read by the app, passed to makeController).
  std::string type = "paper";  ///< paper | authors | dipole | lookahead | no_compensation | no_adaptation | zeta1 | ours

  // --- Speed (Eq. 7)
  double v_max = 0.15;   ///< [paper] V_max, m/s: the robot never pushes faster.
  double v_min = 0.03;   ///< [design] m/s: lower bound on V so the robot never stalls (0 disables).
  bool speed_modulation = true;  ///< [paper] V = V_max / (1 + |mu_gamma|); false: V = V_max.

  // --- Push activation psi_push, a Gaussian over alpha (Sec. V-A)
  double mu_alpha0 = kPi;            ///< [paper] initial mean of alpha (robot behind the object).
  double sigma_alpha0 = kPi / 3.0;   ///< [paper] initial standard deviation of alpha.
  bool adaptation = true;            ///< [paper] learn mu_alpha, sigma_alpha, mu_gamma online.
  double prior_weight = 5.0;         ///< [design] the initial Gaussian counts as this many observations.
  double gamma_prior_weight = 5.0;   ///< [design] mu_gamma starts at 0 worth this many observations.
  bool forget_prior = true;          ///< [design] true: the prior is forgotten like old data, so sigma can
                                     ///< reach sigma_alpha_min once enough observations agree.
  double adapt_memory = 50.0;        ///< [design] effective number of recent observations kept
                                     ///< (exponential forgetting 1 - 1/memory); lets sigma shrink and grow again (Fig. 7).
  double sigma_alpha_min = kPi / 12.0;  ///< [design] lower bound on sigma_alpha (rad).
  double sigma_alpha_max = kPi / 2.0;   ///< [design] upper bound on sigma_alpha (rad).
  double adapt_min_displacement = 0.04; ///< [design] m: the object must move this far before gamma is
                                        ///< measured and anything is learned (above perception noise).
  double gamma_outlier = kPi / 2.0;     ///< [design] |gamma| above this is an outlier (object pushed
                                        ///< backwards or a perception jump): not learned from.

  // --- Compensation (Eq. 6)
  bool compensation = true;  ///< [paper] add v_compensate to the push direction.

  // --- Heading (not in the paper) and limits
  double heading_gain = 1.5;    ///< [design] 1/s: P-gain turning the robot to face the object.
  double max_yaw_rate = 1.0;    ///< [design] rad/s: bound on the heading command.

  // --- Target point (Eq. 1-2)
  double zeta_override = 0.0;   ///< [design] > 0: use this zeta instead of the corridor's (zeta1 sets 1).
  double max_lookahead = 5.0;   ///< [design] m of arc length searched ahead of the object: bounds the
                                ///< per-tick cost; longer than any feasible target in the paper's corridors.
  double lookahead_distance = 1.0;  ///< [design] m: the fixed target distance of the `lookahead` baseline.
  double target_margin = 0.0;   ///< [ours] m: extra clearance subtracted from w/2 in Eq. 2.
  bool least_violation_fallback = false;  ///< [ours] no target satisfies Eq. 2: take the least violating
                                          ///< candidate instead of the nearest waypoint ahead (the default)
                                          ///< when it violates by at most fallback_max_excess.
  double fallback_max_excess = 0.05;      ///< [ours] m, see least_violation_fallback.
  double target_hold_excess = 0.0;        ///< [ours] m, > 0: nothing satisfies Eq. 2: keep the last feasible
                                          ///< target while it violates Eq. 2 by at most this (no flicker).
  double fallback_lookahead = 0.0;        ///< [ours] m, > 0: the fallback target is this far ahead along the
                                          ///< path instead of the nearest waypoint (pushes along, not across).
  double fit_fallback_range = 0.0;        ///< [ours] m, 0..1e3 (0 = off): within this arc length of the goal, when no
                                          ///< target satisfies Eq. 2, the nearest candidate whose straight push fits
                                          ///< the corridor (the robot's pose behind the object and the object's way
                                          ///< to it), before the nearest waypoint ahead.
  double fit_reserve = 0.0;               ///< [ours] m, 0..0.3: what both discs keep inside the edges for fit_fallback.
  double fit_max_miss = 0.05;             ///< [ours] m, 0..0.3: when no candidate fits, fit_fallback takes the one that
                                          ///< misses by least only if it misses by at most this (else the nearest waypoint).
  double target_min_d_max = 0.0;          ///< [ours] m, 0..0.5 (0 = off): target_margin is reduced where it would leave
                                          ///< Eq. 2's d_max bound below this (cappedMargin: small objects in narrow corridors).

  // --- State machine
  double goal_tolerance = 0.1;      ///< [design] m: success = the object's centre this close to the goal.
  double done_margin = 0.0;         ///< [ours] m: the skill stops (done) within goal_tolerance - done_margin,
                                    ///< so perception noise cannot end a push just outside the tolerance.
  double approach_distance = 0.05;  ///< [design] m: gap between robot and object discs under which the
                                    ///< approach is over and pushing/relocating starts.
  double timeout = 300.0;           ///< [design] s: a push taking longer fails ("timeout").
  double no_progress_window = 40.0; ///< [design] s: fail ("no progress") when the object got no closer
                                    ///< to the goal along the path by no_progress_min within this window.
  double no_progress_min = 0.05;    ///< [design] m of progress that resets the no-progress clock.
  double object_lost_timeout = 2.0; ///< [design] s: fail ("object lost") when unseen this long.

  // --- Improvements beyond the paper ([ours], all off in `paper`)
  bool approach_behind = false;  ///< [ours] during the approach, drive to the pushing pose behind
                                 ///< the object around it instead of letting the blend orbit.
  double relocate_clearance = 0.0; ///< [ours] m: while relocating, keep this gap to the object disc
                                   ///< (radial correction) so the robot does not drag it sideways.
  double corridor_guard = 0.0;  ///< [ours] m: when the robot's disc comes this close to the corridor
                                ///< edge, the outward part of its velocity is removed (fully at the
                                ///< edge) and past the edge it is steered back in.
  bool orbit_flip = false;      ///< [ours] with corridor_guard: relocate the long way round when the
                                ///< short way would leave the corridor.
  double stall_flip_time = 0.0; ///< [ours] s, >= 0 (0 = off): while relocating, a robot held below V/4 this long
                                ///< (the corridor guard cancels the short way round) relocates the long way round.
  double push_align_gain = 0.0; ///< [ours] 1/rad, 0..10 (0 = off): while pushing, add the relocation direction scaled by
                                ///< gain x |alpha - pi| (alignCorrection): the robot slides back onto the push line.
  double push_align_max_slip = kPi; ///< [ours] rad, 0..pi: push_align_gain only while the object's last measured
                                    ///< motion was within this of the robot's push direction (pushSlip): a rail
                                    ///< (the wheeled toy) moves along its axis wherever it is pushed from, and
                                    ///< sliding round it only moves the push off its end.
  double push_align_narrow_gain = 0.0; ///< [ours] 1/rad, 0..10 (0 = off): push_align_gain where the robot does not fit
                                      ///< beside the object (2 r_R + r_O > w/2, w = 1.0 m in the protocol; alignGain).
  double push_steer_gain = 0.0; ///< [ours] 0..2 (0 = off): after each gamma measurement while pushing, the push
                                ///< line is rotated off O->T by -gain x the object's motion error against O->T
                                ///< (steerOffset): an object that rolls only along its axis is pushed across it until it turns.
  double push_steer_max = 0.0;  ///< [ours] rad, 0..pi/2: bound on that rotation.
  double push_steer_alpha = 0.35; ///< [ours] rad, 0..pi: steer only after measurements whose mean alpha was this
                                  ///< close to pi (pushed from behind: the motion error is the object's own).
  double push_yaw_steer_gain = 0.0; ///< [ours] 1/s, 0..5 (0 = off): while pushing, the robot turns at -gain x gamma
                                    ///< (pushYawRate) instead of facing the object: its bumper drags the object
                                    ///< back towards the push line.
  double push_yaw_steer_max = 0.5;  ///< [ours] rad/s, 0..3: bound on that turn.
  double push_yaw_window = kPi;     ///< [ours] rad, 0..pi: the turn never takes the heading farther than this off
                                    ///< the bearing to the object (the pipeline sets it from an onboard camera's view).
  double response_max_offset = 0.0; ///< [ours] rad, 0..pi/2 (0 = off): the push line is rotated off O->T to the
                                    ///< push the learned response model (object_response.hpp) says moves the object
                                    ///< along O->T, by at most this (replaces push_steer_gain's integrator).
  double response_turn_distance = 0.0; ///< [ours] m, 0..10 (0 = off): a rail (learned ratio below response_turn_ratio)
                                       ///< whose easy axis lies off O->T is turned onto it within about this much
                                       ///< travel: pushed at the angle to its axis the rotation model asks for.
  double response_turn_ratio = 0.4;    ///< [ours] 0..1: the learned ratio below which the object counts as a rail.
  bool response_rail_gate = false;     ///< [ours] push_align_gain is off round a rail as the response model judges it
                                       ///< (learned ratio below response_turn_ratio) instead of by the last pushSlip.
  double response_turn_max = 0.5;      ///< [ours] rad, 0..pi/2: bound on the push's angle to the axis while turning.
  double response_rotation_prior = -3.0; ///< [ours] 1/m per rad, -100..100: the rotation model's prior slope (how
                                         ///< fast a rail's axis turns per metre per radian of push off it).
  double response_memory = 10.0;    ///< [ours] pushes, 1..1e4: the response model forgets by 1 - 1/memory per push.
  double response_prior_weight = 2.0; ///< [ours] pushes, 0..1e4: the isotropic prior of the response model is worth this.
  double goal_slowdown_distance = 0.0; ///< [ours] m: scale V down linearly inside this distance to the goal.
  double goal_slowdown_min_speed = 0.0; ///< [ours] m/s, 0..v_max: the slowdown never below this.
  double dipole_gain = 1.0;       ///< dipole baseline: speed = dipole_gain * V (Igarashi et al.).

  // --- The authors' published implementation ([authors], read by the `authors` controller only).
  // Departures of squirrel_manipulation's DynamicPush.cpp / PushPlanner.cpp from the paper's text;
  // file and commit of each in control/README.md. Defaults: Senka2112/squirrel_manipulation
  // 1d4b543 (DynamicPush.cpp, the paper's naming alpha / gamma) and 0389e04 (PushPlanner.cpp).
  double authors_prior_count = 100.0;   ///< [authors] 1..1e4: the initial (pi, pi/3) counts as this many samples.
  bool authors_sigma_is_variance = true; ///< [authors] sigma_alpha is a running variance, used as the
                                         ///< Gaussian's width (false: its square root, a standard deviation).
  bool authors_sigma_reset = false;     ///< [authors] sigma_alpha < pi/6 resets it to pi/3 and a mean outside
                                        ///< (pi/2, 3pi/2) resets it to pi (on in squirrel-project d37a47d).
  double authors_alpha_gate = 0.6;      ///< [authors] rad, 0..pi: psi_push = 0 beyond |alpha - pi| > gate
                                        ///< (0.4 in d37a47d).
  double authors_approach_only = 0.46;  ///< [authors] m, >= 0: robot-object centre distance beyond which only
                                        ///< the approach acts (psi_push = 1, no relocation, no Eq. 6); 0 = off.
  double authors_compensation_cap = 0.6; ///< [authors] >= 0: Eq. 6 (weighted by psi_push) is dropped when its
                                         ///< norm exceeds this; 0 = Eq. 6 off.
  double authors_v_floor = 0.08;        ///< [authors] m/s, >= 0: V of Eq. 7 never below this (0.05 in d37a47d).
  bool authors_target_hold = true;      ///< [authors] the previous target is kept when the best candidate is the
                                        ///< waypoint right after the nearest one.
  double authors_start_lookahead = 0.3; ///< [authors] m, > 0: near the path's start (first 3 waypoints) the target
                                        ///< is this far ahead; within it of the goal, the goal.
  double authors_gamma_min_step = 0.0;  ///< [authors] m, >= 0: gamma is sampled every tick the object moved more
                                        ///< than this (0: every tick it moved at all).
  bool authors_gamma_abs = true;        ///< [authors] gamma = |expected - executed direction| (false: signed, and
                                        ///< improvement = a drop by more than 0.01 rad, d37a47d).
  double authors_heading_kp = 0.6;      ///< [authors] 1/s, >= 0: heading PID proportional gain (1.6 in d37a47d).
  double authors_heading_kd = 0.4;      ///< [authors] s, >= 0: heading PID derivative gain.
  double authors_max_yaw_rate = 0.6;    ///< [authors] rad/s, > 0: heading command bound.
  double authors_heading_pause = 0.3;   ///< [authors] rad, > 0: translation paused while the heading error
                                        ///< (object bearing - yaw, signed) exceeds this.
  double authors_curve_robot_term = 1.0; ///< [authors] 1..2: Eq. 2's d_max condition is w/2 - zeta (d_max + k r_R)
                                        ///< >= 0 with this k: 1 in PushPlanner.cpp 0389e04 (`robot_diameter_ / 2`),
                                        ///< 2 in the paper's text and an earlier PushPlanner.cpp (`robot_diameter_`).

  /// Not a parameter: the keys loadSkillParams found in the scene. The `ours`
  /// controller applies its improvements to every other key (withImprovements).
  std::vector<std::string> explicit_keys;
  /// The scene's `controller:` mapping set `key` (it keeps the scene's value).
  bool isExplicit(const std::string& key) const {
    return std::find(explicit_keys.begin(), explicit_keys.end(), key) != explicit_keys.end();
  }
};

/// Reads the scene's `controller:` mapping. Every key is optional (default
/// above); the keys present are listed in explicit_keys. An unknown key, a
/// value of the wrong type or out of range throws cp::InputError naming the
/// file and the key.
SkillParams loadSkillParams(const cp::YamlReader& controller_node);

/// Throws cp::InputError (naming `where` and the field) when a value is out of range.
void validate(const SkillParams& p, const std::string& where = "controller");

}  // namespace cp::control
