#include "control/skill_param_table.hpp"

#include <algorithm>
#include <charconv>

#include "control/controller_factory.hpp"

namespace cp::control {

namespace {

using S = SkillParams;
using K = SkillParamDecl::Kind;

struct Range {
  double lo, hi;
  bool lo_open;
};
/// [lo, hi]
constexpr Range in(double lo, double hi) { return {lo, hi, false}; }
/// (lo, hi]
constexpr Range above(double lo, double hi) { return {lo, hi, true}; }

// The upper bounds are far beyond any tuning (the Robotino's 1 m/s, a day of
// timeout, 100 m of look-ahead) but keep a typo such as 1e308 out, which
// would otherwise "deliver" at once (a goal tolerance) or never end.
constexpr double kDay = 86400.0;  // s

SkillParamDecl num(const char* key, double S::*m, double def, Range r, const char* unit, const char* origin,
                   const char* description) {
  SkillParamDecl d;
  d.key = key;
  d.kind = K::Number;
  d.number = m;
  d.default_number = def;
  d.lo = r.lo;
  d.hi = r.hi;
  d.lo_open = r.lo_open;
  d.unit = unit;
  d.origin = origin;
  d.description = description;
  return d;
}

SkillParamDecl flag(const char* key, bool S::*m, bool def, const char* origin, const char* description) {
  SkillParamDecl d;
  d.key = key;
  d.kind = K::Flag;
  d.flag = m;
  d.default_flag = def;
  d.origin = origin;
  d.description = description;
  return d;
}

SkillParamDecl text(const char* key, std::string S::*m, const char* def, const char* origin, const char* description) {
  SkillParamDecl d;
  d.key = key;
  d.kind = K::Text;
  d.text = m;
  d.default_text = def;
  d.origin = origin;
  d.description = description;
  return d;
}

std::vector<SkillParamDecl> declare() {
  // [paper]: Krivic, Ugur, Piater, Sec. IV-V. [design]: our choice where the
  // paper is silent (docs/architecture.md). [ours]: improvements beyond the
  // paper, off by default (the `ours` preset switches them on). [authors]:
  // departures of the authors' published code, read by `authors` only.
  return {
      text("type", &S::type, "paper", "design", "which controller runs (makeController; a scene without it runs ours)"),
      // Speed (Eq. 7)
      num("v_max", &S::v_max, 0.15, above(0, 1), "m/s", "paper", "V_max: the robot never pushes faster"),
      num("v_min", &S::v_min, 0.03, in(0, 1), "m/s", "design",
          "lower bound on V so the robot never stalls (0 = off; at most v_max)"),
      flag("speed_modulation", &S::speed_modulation, true, "paper", "V = V_max / (1 + abs(mu_gamma)); false: V = V_max"),
      // Push activation psi_push, a Gaussian over alpha (Sec. V-A)
      num("mu_alpha0", &S::mu_alpha0, kPi, in(-10, 10), "rad", "paper",
          "initial mean of alpha (robot behind the object)"),
      num("sigma_alpha0", &S::sigma_alpha0, kPi / 3.0, above(0, 10), "rad", "paper",
          "initial standard deviation of alpha"),
      flag("adaptation", &S::adaptation, true, "paper", "learn mu_alpha, sigma_alpha, mu_gamma online"),
      num("prior_weight", &S::prior_weight, 5.0, in(0, 1e4), "", "design",
          "the initial Gaussian counts as this many observations"),
      num("gamma_prior_weight", &S::gamma_prior_weight, 5.0, in(0, 1e4), "", "design",
          "mu_gamma starts at 0 worth this many observations"),
      flag("forget_prior", &S::forget_prior, true, "design",
           "the prior is forgotten like old data, so sigma can reach sigma_alpha_min"),
      num("adapt_memory", &S::adapt_memory, 50.0, in(1, 1e6), "", "design",
          "effective number of recent observations kept (forgetting 1 - 1/memory, Fig. 7)"),
      num("sigma_alpha_min", &S::sigma_alpha_min, kPi / 12.0, above(0, 10), "rad", "design",
          "lower bound on sigma_alpha (at most sigma_alpha_max)"),
      num("sigma_alpha_max", &S::sigma_alpha_max, kPi / 2.0, above(0, 10), "rad", "design", "upper bound on sigma_alpha"),
      num("adapt_min_displacement", &S::adapt_min_displacement, 0.04, above(0, 10), "m", "design",
          "the object must move this far before gamma is measured (above perception noise)"),
      num("gamma_outlier", &S::gamma_outlier, kPi / 2.0, above(0, 10), "rad", "design",
          "abs(gamma) above this is an outlier (pushed backwards, a perception jump): not learned from"),
      // Compensation (Eq. 6)
      flag("compensation", &S::compensation, true, "paper", "add v_compensate (Eq. 6) to the push direction"),
      // Heading and limits
      num("heading_gain", &S::heading_gain, 1.5, in(0, 100), "1/s", "design", "P-gain turning the robot to face the object"),
      num("max_yaw_rate", &S::max_yaw_rate, 1.0, in(0, 10), "rad/s", "design", "bound on the heading command"),
      // Target point (Eq. 1-2)
      num("zeta_override", &S::zeta_override, 0.0, in(0, 1), "", "design",
          "> 0: this zeta instead of the corridor's (0 = from the corridor)"),
      num("max_lookahead", &S::max_lookahead, 5.0, above(0, 100), "m", "design",
          "arc length searched ahead of the object (bounds the per-tick cost)"),
      num("lookahead_distance", &S::lookahead_distance, 1.0, above(0, 100), "m", "baseline",
          "the fixed target distance of the `lookahead` baseline"),
      num("target_margin", &S::target_margin, 0.0, in(0, 10), "m", "ours", "extra clearance subtracted from w/2 in Eq. 2"),
      flag("least_violation_fallback", &S::least_violation_fallback, false, "ours",
           "no target satisfies Eq. 2: the least violating candidate (by at most fallback_max_excess)"),
      num("fallback_max_excess", &S::fallback_max_excess, 0.05, in(0, 10), "m", "ours", "see least_violation_fallback"),
      num("target_hold_excess", &S::target_hold_excess, 0.0, in(0, 10), "m", "ours",
          "> 0: keep the last feasible target while it violates Eq. 2 by at most this"),
      num("fallback_lookahead", &S::fallback_lookahead, 0.0, in(0, 100), "m", "ours",
          "> 0: the fallback target is this far ahead along the path, not the nearest waypoint"),
      num("fit_fallback_range", &S::fit_fallback_range, 0.0, in(0, 1e3), "m", "ours",
          "within this arc length of the goal: the nearest candidate whose straight push fits (0 = off)"),
      num("fit_reserve", &S::fit_reserve, 0.0, in(0, 0.3), "m", "ours",
          "what both discs keep inside the edges for fit_fallback_range"),
      num("fit_max_miss", &S::fit_max_miss, 0.05, in(0, 0.3), "m", "ours",
          "no candidate fits: the one that misses by least, if by at most this"),
      num("target_min_d_max", &S::target_min_d_max, 0.0, in(0, 0.5), "m", "ours",
          "target_margin reduced where it would leave Eq. 2's d_max below this (0 = off)"),
      num("target_object_reserve", &S::target_object_reserve, 0.0, in(0, 0.5), "m", "ours",
          "Eq. 2's d_max also keeps the object's disc this far inside the edges along the push line (0 = off)"),
      // State machine
      num("goal_tolerance", &S::goal_tolerance, 0.1, above(0, 2), "m", "design",
          "success: the object's centre this close to the goal"),
      num("done_margin", &S::done_margin, 0.0, in(0, 2), "m", "ours",
          "the skill stops within goal_tolerance - done_margin (less than goal_tolerance)"),
      num("approach_distance", &S::approach_distance, 0.05, in(0, 10), "m", "design",
          "gap between the discs under which the approach is over"),
      num("timeout", &S::timeout, 300.0, above(0, kDay), "s", "design", "a push taking longer fails (\"timeout\")"),
      num("no_progress_window", &S::no_progress_window, 40.0, above(0, kDay), "s", "design",
          "fail (\"no progress\") without no_progress_min of progress within this"),
      num("no_progress_min", &S::no_progress_min, 0.05, in(0, 100), "m", "design",
          "progress along the path that resets the no-progress clock"),
      num("object_lost_timeout", &S::object_lost_timeout, 2.0, above(0, kDay), "s", "design",
          "fail (\"object lost\") when unseen this long"),
      // Improvements beyond the paper
      flag("approach_behind", &S::approach_behind, false, "ours",
           "the approach drives round the object to the pushing pose behind it"),
      num("relocate_clearance", &S::relocate_clearance, 0.0, in(0, 10), "m", "ours",
          "while relocating, keep this gap to the object's disc"),
      num("corridor_guard", &S::corridor_guard, 0.0, in(0, 10), "m", "ours",
          "this close to the edge the outward velocity is removed; past it the robot is steered back"),
      num("corridor_guard_room", &S::corridor_guard_room, 1.0, in(0, 1), "", "ours",
          "share of 2 r_R + r_O - w/2 (where > 0) the guard and the fit test let the robot go past the edge"),
      num("corridor_guard_min_angle", &S::corridor_guard_min_angle, 0.0, in(0, 1.5), "rad", "ours",
          "where the robot inside the corridor cannot push an object on the path from this far off behind, all of that room (0 = off)"),
      flag("corridor_start_room", &S::corridor_start_room, false, "ours",
           "the guard lets the robot stay as far past the edge as it was put (behind the path's start) until it is first inside"),
      num("done_stall_time", &S::done_stall_time, 0.0, in(0, kDay), "s", "ours",
          "the object within goal_tolerance this long without coming 1 cm closer: delivered (0 = off)"),
      flag("orbit_flip", &S::orbit_flip, false, "ours",
           "with corridor_guard: relocate the long way round when the short way leaves the corridor"),
      num("stall_flip_time", &S::stall_flip_time, 0.0, in(0, kDay), "s", "ours",
          "relocating below V/4 this long: relocate the long way round (0 = off)"),
      num("stall_fit_time", &S::stall_fit_time, 0.0, in(0, kDay), "s", "ours",
          "no progress this long: the fitting fallback target along the whole path until the object moves on (0 = off)"),
      num("stall_room_time", &S::stall_room_time, 0.0, in(0, kDay), "s", "ours",
          "no progress this long: the guard lets the robot take all of its room past the edge until 0.1 m of progress (0 = off)"),
      num("push_align_gain", &S::push_align_gain, 0.0, in(0, 10), "1/rad", "ours",
          "while pushing, add the relocation direction x gain x abs(alpha - pi) (0 = off)"),
      num("push_align_max_slip", &S::push_align_max_slip, kPi, in(0, kPi), "rad", "ours",
          "push_align_gain only while the object moved within this of the push direction"),
      num("push_align_narrow_gain", &S::push_align_narrow_gain, 0.0, in(0, 10), "1/rad", "ours",
          "push_align_gain where the robot does not fit beside the object (0 = off)"),
      num("push_steer_gain", &S::push_steer_gain, 0.0, in(0, 2), "", "ours",
          "the push line rotated by -gain x the object's motion error against O->T (0 = off)"),
      num("push_steer_max", &S::push_steer_max, 0.0, in(0, kPi / 2.0), "rad", "ours", "bound on that rotation"),
      num("push_steer_alpha", &S::push_steer_alpha, 0.35, in(0, kPi), "rad", "ours",
          "steer only after measurements whose mean alpha was this close to pi"),
      num("push_yaw_steer_gain", &S::push_yaw_steer_gain, 0.0, in(0, 5), "1/s", "ours",
          "while pushing, turn at -gain x gamma instead of facing the object (0 = off)"),
      num("push_yaw_steer_max", &S::push_yaw_steer_max, 0.5, in(0, 3), "rad/s", "ours", "bound on that turn"),
      num("push_yaw_window", &S::push_yaw_window, kPi, in(0, kPi), "rad", "ours",
          "that turn keeps the heading within this of the bearing to the object"),
      num("response_turn_ratio", &S::response_turn_ratio, 0.4, in(0, 1), "", "ours",
          "learned ratio below which response_rail_gate counts the object as a rail"),
      flag("response_rail_gate", &S::response_rail_gate, false, "ours",
           "push_align_gain off round a rail as the response model judges it"),
      num("response_memory", &S::response_memory, 10.0, in(1, 1e4), "pushes", "ours",
          "the response model forgets by 1 - 1/memory per push"),
      num("response_prior_weight", &S::response_prior_weight, 2.0, in(0, 1e4), "pushes", "ours",
          "weight of the response model's isotropic prior"),
      num("goal_slowdown_distance", &S::goal_slowdown_distance, 0.0, in(0, 100), "m", "ours",
          "scale V down linearly inside this distance to the goal"),
      num("goal_slowdown_min_speed", &S::goal_slowdown_min_speed, 0.0, in(0, 1), "m/s", "ours",
          "the slowdown never below this (at most v_max)"),
      num("dipole_gain", &S::dipole_gain, 1.0, above(0, 100), "", "baseline",
          "dipole baseline: speed = dipole_gain x V (Igarashi et al.)"),
      // The authors' published implementation: Senka2112/squirrel_manipulation
      // 1d4b543 (DynamicPush.cpp) and 0389e04 (PushPlanner.cpp); control/README.md.
      num("authors_prior_count", &S::authors_prior_count, 100.0, in(1, 1e4), "", "authors",
          "the initial (pi, pi/3) counts as this many samples"),
      flag("authors_sigma_is_variance", &S::authors_sigma_is_variance, true, "authors",
           "sigma_alpha is a running variance used as the width (false: its square root)"),
      flag("authors_sigma_reset", &S::authors_sigma_reset, false, "authors",
           "sigma_alpha < pi/6 resets it to pi/3, a mean outside (pi/2, 3pi/2) to pi"),
      num("authors_alpha_gate", &S::authors_alpha_gate, 0.6, in(0, kPi), "rad", "authors",
          "psi_push = 0 beyond abs(alpha - pi) > gate"),
      num("authors_approach_only", &S::authors_approach_only, 0.46, in(0, 10), "m", "authors",
          "centre distance beyond which only the approach acts (0 = off)"),
      num("authors_compensation_cap", &S::authors_compensation_cap, 0.6, in(0, 10), "", "authors",
          "Eq. 6 dropped when its norm exceeds this (0 = Eq. 6 off)"),
      num("authors_v_floor", &S::authors_v_floor, 0.08, in(0, 1), "m/s", "authors", "V of Eq. 7 never below this"),
      flag("authors_target_hold", &S::authors_target_hold, true, "authors",
           "keep the previous target when the best is the waypoint after the nearest"),
      num("authors_start_lookahead", &S::authors_start_lookahead, 0.3, above(0, 100), "m", "authors",
          "near the path's start the target is this far ahead; within it of the goal, the goal"),
      num("authors_gamma_min_step", &S::authors_gamma_min_step, 0.0, in(0, 10), "m", "authors",
          "gamma sampled every tick the object moved more than this"),
      flag("authors_gamma_abs", &S::authors_gamma_abs, true, "authors",
           "gamma = abs(expected - executed direction) (false: signed)"),
      num("authors_heading_kp", &S::authors_heading_kp, 0.6, in(0, 100), "1/s", "authors",
          "heading PID proportional gain"),
      num("authors_heading_kd", &S::authors_heading_kd, 0.4, in(0, 100), "s", "authors", "heading PID derivative gain"),
      num("authors_max_yaw_rate", &S::authors_max_yaw_rate, 0.6, above(0, 10), "rad/s", "authors",
          "heading command bound"),
      num("authors_heading_pause", &S::authors_heading_pause, 0.3, above(0, kDay), "rad", "authors",
          "translation paused while the heading error exceeds this"),
      num("authors_curve_robot_term", &S::authors_curve_robot_term, 1.0, in(1, 2), "", "authors",
          "k in Eq. 2's w/2 - zeta (d_max + k r_R) >= 0 (1: PushPlanner.cpp 0389e04, 2: the paper)"),
  };
}

/// pi and its simple fractions by name, every other number as the shortest
/// text that reads back as the same double.
std::string numberText(double v) {
  const struct {
    double value;
    const char* name;
  } named[] = {{kPi, "pi"}, {kPi / 2.0, "pi/2"}, {kPi / 3.0, "pi/3"}, {kPi / 12.0, "pi/12"}};
  for (const auto& n : named)
    if (v == n.value) return n.name;
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string SkillParamDecl::defaultText() const {
  switch (kind) {
    case Kind::Number: return numberText(default_number);
    case Kind::Flag: return default_flag ? "true" : "false";
    case Kind::Text: return default_text;
  }
  return "";
}

std::string SkillParamDecl::rangeText() const {
  if (kind == Kind::Flag) return "true / false";
  if (kind == Kind::Text) {
    std::string names;
    for (const std::string& n : controllerNames()) names += (names.empty() ? "" : ", ") + n;
    return names;
  }
  std::string out = lo_open ? "(" : "[";
  out += numberText(lo);
  out += ", ";
  out += numberText(hi);
  out += "]";
  return out;
}

const std::vector<SkillParamDecl>& skillParamDecls() {
  static const std::vector<SkillParamDecl> decls = declare();
  return decls;
}

const SkillParamDecl* findSkillParam(const std::string& key) {
  for (const SkillParamDecl& d : skillParamDecls())
    if (key == d.key) return &d;
  return nullptr;
}

std::string nearestSkillParam(const std::string& key) {
  std::string best;
  std::size_t best_distance = 4;
  for (const SkillParamDecl& d : skillParamDecls()) {
    const std::size_t e = editDistance(key, d.key);
    if (e < best_distance) best_distance = e, best = d.key;
  }
  return best;
}

std::string skillParamsMarkdownTable() {
  std::string out = "| key | default | range | unit | origin | what |\n|---|---|---|---|---|---|\n";
  for (const SkillParamDecl& d : skillParamDecls()) {
    out += std::string("| `") + d.key + "` | " + d.defaultText() + " | " + d.rangeText() + " | " + d.unit + " | " +
           d.origin + " | " + d.description + " |\n";
  }
  return out;
}

SkillParams::SkillParams() {
  for (const SkillParamDecl& d : skillParamDecls()) {
    switch (d.kind) {
      case SkillParamDecl::Kind::Number: this->*d.number = d.default_number; break;
      case SkillParamDecl::Kind::Flag: this->*d.flag = d.default_flag; break;
      case SkillParamDecl::Kind::Text: this->*d.text = d.default_text; break;
    }
  }
}

}  // namespace cp::control
