#include "control/authors_controller.hpp"

#include <algorithm>
#include <cmath>

#include "control/motion_law.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"

namespace cp::control {

AuthorsPushController::AuthorsPushController(const SkillParams& p, std::string name)
    : name_(std::move(name)), p_(p) {}

void AuthorsPushController::reset(const Corridor& corridor, const Vec2& goal) {
  if (corridor.path().empty()) throw InputError("controller: the corridor has no waypoints");
  if (!isFinite(goal)) throw InputError("controller: the goal is not finite");
  corridor_ = corridor;
  goal_ = goal;
  selector_.reset(corridor_, p_.authors_start_lookahead, p_.authors_target_hold, p_.authors_curve_robot_term);
  alpha_stats_.reset(p_.mu_alpha0, p_.sigma_alpha0, p_.authors_prior_count, p_.authors_sigma_is_variance,
                     p_.authors_sigma_reset);
  gamma_mean_.reset();
  heading_.reset();
  state_ = PushState::Approach;
  reason_ = "approaching the object";
  watchdog_.reset();
  t_prev_ = kNaN;
  have_prev_ = false;
  gamma_ = gamma_old_ = 0.0;
  have_gamma_ = false;
  ready_ = true;
}

SkillOutput AuthorsPushController::stopped(SkillOutput out, const std::string& reason) const {
  out.cmd = Twist2{};
  out.state = state_;
  out.reason = reason;
  out.mu_alpha = wrapAngle(alpha_stats_.mu());
  out.sigma_alpha = alpha_stats_.width();
  out.mu_gamma = gamma_mean_.mu();
  if (have_gamma_) out.gamma = gamma_;
  return out;
}

SkillOutput AuthorsPushController::halt(SkillOutput out, const WatchVerdict& v) {
  if (v.kind != WatchVerdict::Kind::Hold) {
    state_ = v.kind == WatchVerdict::Kind::Done ? PushState::Done : PushState::Failed;
    reason_ = v.reason;
  }
  return stopped(std::move(out), v.reason);
}

void AuthorsPushController::learn(const Vec2& o, double alpha) {
  // Every tick the object moved (by more than authors_gamma_min_step): gamma
  // from the previous tick's target; the previous tick's alpha is a sample of
  // the push Gaussian when gamma improved.
  if ((o - prev_object_).norm() > p_.authors_gamma_min_step) {
    const double g = authorsGamma(prev_object_, prev_target_, o, p_.authors_gamma_abs);
    prev_object_ = o;
    if (p_.adaptation) {
      gamma_mean_.observe(g);
      if (have_gamma_ && authorsImproved(g, gamma_old_, p_.authors_gamma_abs)) alpha_stats_.observe(prev_alpha_);
    }
    gamma_ = g;
    gamma_old_ = g;
    have_gamma_ = true;
  }
  prev_alpha_ = alpha;
}

SkillOutput AuthorsPushController::step(const SkillInput& in) {
  SkillOutput out;
  out.state = state_;
  if (!ready_) {
    out.reason = "not reset";
    return out;
  }
  if (state_ == PushState::Done || state_ == PushState::Failed) return stopped(out, reason_);
  const WatchVerdict admitted = watchdog_.admit(in, goal_, p_);
  // The heading loop's step, from the last tick whatever it did (0 on the first).
  const double dt = std::isfinite(t_prev_) ? in.t - t_prev_ : 0.0;
  if (std::isfinite(in.t)) t_prev_ = in.t;
  if (!admitted.go()) return halt(out, admitted);
  const Vec2 o = in.object;
  if (!isFinite(in.robot)) return stopped(out, "invalid input: robot pose is not finite");

  const AuthorsTarget tp = selector_.select(o);
  const Vec2 t = (tp.point - o).norm() > 1e-9 ? tp.point : goal_;
  out.target = t;

  // No progress, as for every controller: the distance left along the path
  // (from the nearest waypoint) or to the goal has not dropped enough.
  const Path& path = corridor_.path();
  const double remaining = std::max(path.length() - path.arcLength(tp.nearest), (o - goal_).norm());
  if (const WatchVerdict v = watchdog_.progress(in.t, remaining, p_); !v.go()) return halt(out, v);

  const Vec2 r = in.robot.position();
  const double alpha = authorsAlpha(r, o, t);
  if (!have_prev_) {
    prev_object_ = o;
    prev_target_ = t;
    prev_alpha_ = alpha;
    have_prev_ = true;
  }
  learn(o, alpha);
  prev_target_ = t;

  const double dist = (r - o).norm();
  const AuthorsActivation act = authorsActivation(alpha, alpha_stats_.mu(), alpha_stats_.width(), dist,
                                                  p_.authors_approach_only, p_.authors_alpha_gate);
  const Vec2 v_push = act.push * pushDirection(alpha);
  const Vec2 v_rel = act.relocate * relocateDirection(alpha);
  const double gamma = have_gamma_ ? gamma_ : 0.0;
  const Vec2 v_comp = p_.compensation && act.compensate
                          ? authorsCompensation(gamma, gamma_mean_.mu(), act.push, act.relocate,
                                                p_.authors_compensation_cap)
                          : Vec2(Vec2::Zero());
  const Vec2 v_o = v_push + v_rel + v_comp;
  const double speed = p_.speed_modulation ? authorsSpeed(p_.v_max, gamma_mean_.mu(), p_.authors_v_floor)
                                           : p_.v_max;

  const double face = dist > 1e-9 ? std::atan2(o.y() - r.y(), o.x() - r.x()) : in.robot.yaw;
  const AuthorsHeading::Command h =
      heading_.step(angleDiff(face, in.robot.yaw), dt, p_.authors_heading_kp, p_.authors_heading_kd,
                    p_.authors_max_yaw_rate, p_.authors_heading_pause);
  Vec2 v_world = Vec2::Zero();
  const double n = v_o.norm();
  if (n > 1e-9 && std::isfinite(n) && !h.pause) v_world = objectToWorld(v_o / n, o, t) * speed;
  const Vec2 v_robot = in.robot.rotateToLocal(v_world);
  out.cmd = Twist2{v_robot.x(), v_robot.y(), h.wz};
  if (!isFinite(out.cmd)) out.cmd = Twist2{};

  out.alpha = wrapAngle(alpha);
  out.mu_alpha = wrapAngle(alpha_stats_.mu());
  out.sigma_alpha = alpha_stats_.width();
  out.mu_gamma = gamma_mean_.mu();
  if (have_gamma_) out.gamma = gamma_;
  out.psi_push = act.push;
  out.speed = v_world.norm();
  out.v_push = objectToWorld(v_push, o, t);
  out.v_relocate = objectToWorld(v_rel, o, t);
  out.v_compensate = objectToWorld(v_comp, o, t);
  state_ = act.approaching ? PushState::Approach : (act.push >= 0.5 ? PushState::Push : PushState::Relocate);
  out.state = state_;
  out.reason = toString(state_);
  reason_ = out.reason;
  return out;
}

}  // namespace cp::control
