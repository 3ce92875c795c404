#include "control/reactive_controller.hpp"

#include <algorithm>
#include <cmath>

#include "control/motion_law.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"

namespace cp::control {

namespace {
// m: the robot counts as touching the object within this of the approach
// distance (the bounding disc is larger than a box's faces, so a push has gap < 0).
constexpr double kContactSlack = 0.02;
// m: less progress than this counts as none for stall_fit_time.
constexpr double kStallProgress = 0.02;

TargetPointConfig targetConfig(const SkillParams& p) {
  TargetPointConfig c;
  c.zeta_override = p.zeta_override;
  c.max_lookahead = p.max_lookahead;
  c.margin = p.target_margin;
  c.least_violation_fallback = p.least_violation_fallback;
  c.fallback_max_excess = p.fallback_max_excess;
  c.hold_excess = p.target_hold_excess;
  c.fallback_lookahead = p.fallback_lookahead;
  c.fit_fallback_range = p.fit_fallback_range;
  c.fit_reserve = p.fit_reserve;
  c.fit_max_miss = p.fit_max_miss;
  c.min_d_max = p.target_min_d_max;
  c.object_reserve = p.target_object_reserve;
  c.room_share = p.corridor_guard_room;
  c.room_min_angle = p.corridor_guard_min_angle;
  return c;
}
}  // namespace

ReactivePushController::ReactivePushController(std::string name, const SkillParams& p, MotionLaw law,
                                               TargetMode target)
    : name_(std::move(name)), p_(p), law_(law), target_mode_(target) {}

void ReactivePushController::reset(const Corridor& corridor, const Vec2& goal) {
  if (corridor.path().empty()) throw InputError("controller: the corridor has no waypoints");
  if (!isFinite(goal)) throw InputError("controller: the goal is not finite");
  corridor_ = corridor;
  goal_ = goal;
  selector_.reset(corridor_, targetConfig(p_));
  alpha_stats_.reset(p_);
  gamma_stats_.reset(p_);
  state_ = PushState::Approach;
  reason_ = "approaching the object";
  watchdog_.reset();
  ref_valid_ = false;
  alpha_dev_sum_ = 0.0;
  alpha_count_ = 0;
  gamma_ = 0.0;
  have_gamma_ = false;
  prev_abs_gamma_ = 0.0;
  orbit_flip_side_ = 0.0;
  t_stall_ = 0.0;
  fit_anywhere_ = false;
  best_remaining_ = 1e300;
  t_best_remaining_ = 0.0;
  t_last_ = 0.0;
  room_latch_ = StallLatch(p_.stall_room_time, kStallProgress);
  start_room_.reset();
  steer_ = ref_steer_ = 0.0;
  slip_ = 0.0;
  ObjectResponseConfig rc;
  rc.memory = p_.response_memory;
  rc.prior_weight = p_.response_prior_weight;
  response_.reset(rc);
  push_dir_sum_ = Vec2::Zero();
  push_ticks_ = 0;
  rolling_.reset(RollingAxisConfig{});
  body_frame_ = false;
  last_yaw_ = ref_yaw_ = 0.0;
  ready_ = true;
}

SkillOutput ReactivePushController::stopped(SkillOutput out, const std::string& reason) const {
  out.cmd = Twist2{};
  out.state = state_;
  out.reason = reason;
  fillAdaptation(out);
  return out;
}

SkillOutput ReactivePushController::halt(SkillOutput out, const WatchVerdict& v) {
  if (v.kind != WatchVerdict::Kind::Hold) {
    state_ = v.kind == WatchVerdict::Kind::Done ? PushState::Done : PushState::Failed;
    reason_ = v.reason;
  }
  return stopped(std::move(out), v.reason);
}

void ReactivePushController::fillAdaptation(SkillOutput& out) const {
  out.mu_alpha = alpha_stats_.mu();
  out.sigma_alpha = alpha_stats_.sigma();
  out.mu_gamma = gamma_stats_.mu();
  if (have_gamma_) out.gamma = gamma_;
  if (rolling_.evidence() > 0.0) {
    out.learned_axis = rolling_.axis();
    out.learned_consistency = rolling_.consistency();
    out.learned_rail = rolling_.rolls() ? 1.0 : 0.0;
  }
}

void ReactivePushController::learn(const Vec2& object, const Vec2& target, double alpha, const Vec2& robot,
                                   bool pushing) {
  if (!ref_valid_) {
    ref_object_ = object;
    ref_target_ = target;
    ref_steer_ = steer_;
    ref_yaw_ = responseFrameYaw();
    alpha_dev_sum_ = 0.0;
    alpha_count_ = 0;
    push_dir_sum_ = Vec2::Zero();
    push_ticks_ = 0;
    ref_valid_ = true;
  }
  alpha_dev_sum_ += angleDiff(alpha, kPi);
  ++alpha_count_;
  if (pushing && (object - robot).norm() > 1e-9) {
    push_dir_sum_ += (object - robot).normalized();
    ++push_ticks_;
  }
  if ((object - ref_object_).norm() < p_.adapt_min_displacement) return;
  // [ours] The response model learns from displacements the robot made by
  // pushing (at least 80 % of the ticks in contact, in the push state); a
  // pushed object never moves against the push, so such a step is noise.
  const Vec2 moved = object - ref_object_;
  const bool pushed = push_ticks_ >= 0.8 * alpha_count_ && moved.dot(push_dir_sum_) > 0.0;
  if (responseOn() && pushed) learnResponse(push_dir_sum_, moved, ref_yaw_, responseFrameYaw());

  const double g = motionError(ref_object_, ref_target_, object);
  const double alpha_mean = wrapAngle(kPi + alpha_dev_sum_ / alpha_count_);
  ref_valid_ = false;  // the next measurement starts here
  if (!std::isfinite(g) || std::abs(g) > p_.gamma_outlier) return;
  slip_ = pushSlip(g, alpha_dev_sum_ / alpha_count_);
  // Sec. V-A: the alphas that made the motion error shrink are the samples of
  // p(alpha | d|gamma|/dt < 0), the push activation.
  if (p_.adaptation) {
    if (have_gamma_ && std::abs(g) < prev_abs_gamma_) alpha_stats_.observe(alpha_mean);
    gamma_stats_.observe(g);
  }
  // [ours] The push line was steered by ref_steer_ off O->T: the object's
  // motion error against O->T is g + ref_steer_.
  // Only from pushes from (nearly) behind: pushed from the side, any object goes off the line.
  if (state_ == PushState::Push && std::abs(angleDiff(alpha_mean, kPi)) <= p_.push_steer_alpha)
    steer_ = steerOffset(steer_, g + ref_steer_, p_.push_steer_gain, p_.push_steer_max);
  gamma_ = g;
  prev_abs_gamma_ = std::abs(g);
  have_gamma_ = true;
  ref_object_ = object;
  ref_target_ = target;
  ref_steer_ = steer_;
  ref_yaw_ = responseFrameYaw();
  alpha_dev_sum_ = 0.0;
  alpha_count_ = 0;
  push_dir_sum_ = Vec2::Zero();
  push_ticks_ = 0;
  ref_valid_ = true;
}

void ReactivePushController::learnResponse(const Vec2& push, const Vec2& moved, double yaw0, double yaw1) {
  // Held in the object's frame (the yaw halfway through the step): a cart
  // that turns keeps its learned axis, which in the world frame would have
  // to be forgotten and learned again. The push's angle to the motion is the
  // same in either frame.
  const double yaw_mid = yaw0 + 0.5 * angleDiff(yaw1, yaw0);
  const Pose2 frame{0.0, 0.0, yaw_mid};
  response_.observe(frame.rotateToLocal(push), frame.rotateToLocal(moved));
  // The rolling axis (the telemetry's learned_axis), from what the object
  // did in its own frame: only with the yaw measured.
  if (body_frame_) rolling_.observe(frame.rotateToLocal(push), frame.rotateToLocal(moved));
}

void ReactivePushController::updateFitAnywhere(double t, double remaining) {
  // [ours] No progress for stall_fit_time: the target's pushing pose may lie
  // where the corridor guard does not let the robot go (an object at the
  // edge, the target beside it across the path). The fitting fallback, which
  // asks only for pushes that fit inside the corridor, then applies along the
  // whole path until the object has made kFitProgress of progress.
  constexpr double kFitProgress = 0.1;  // m
  if (!(remaining < best_remaining_ - (fit_anywhere_ ? kFitProgress : kStallProgress))) {
    if (!fit_anywhere_ && t - t_best_remaining_ > p_.stall_fit_time) {
      fit_anywhere_ = true;
      best_remaining_ = remaining;
      t_best_remaining_ = t;
    }
    return;
  }
  fit_anywhere_ = false;
  best_remaining_ = remaining;
  t_best_remaining_ = t;
}

bool ReactivePushController::railLike() const {
  if (p_.response_rail_gate) return response_.evidence() > 0.0 && response_.ratio() < p_.response_turn_ratio;
  return std::abs(slip_) > p_.push_align_max_slip;
}

ReactivePushController::RobotMargin ReactivePushController::robotMargin(const Vec2& robot,
                                                                        double s_object) const {
  // The robot's projection is searched near the object's: O(window).
  const Path& path = corridor_.path();
  const PathProjection pr = path.projectWindow(robot, s_object - 2.0, s_object + 2.0);
  RobotMargin m;
  if (!(pr.distance > 1e-6)) return m;
  m.n_out = (robot - pr.point) / pr.distance;
  // Where the robot cannot fit beside the object (2 r_R + r_O > w/2, the
  // paper's zeta < 1 case), relocating needs that much room past the edge.
  const double half = 0.5 * corridor_.widthAtArc(pr.s);
  // corridor_guard_room: how much of that room; all of it while the push is
  // stuck without it (stall_room_time) and in a corridor too narrow to steer
  // the object from inside (corridor_guard_min_angle).
  const double share = room_latch_.closed() ? 1.0
                                            : guardRoomShare(half, corridor_.robotRadius(), corridor_.objectRadius(),
                                                             p_.corridor_guard_room, p_.corridor_guard_min_angle);
  const double room = guardRoom(half, corridor_.robotRadius(), corridor_.objectRadius(), share);
  // A few centimetres of the guard are kept in reserve: perception noise and
  // the base's acceleration limit carry the robot a little past where it is stopped.
  constexpr double kReserve = 0.02;
  m.margin = half + room - corridor_.robotRadius() - pr.distance - kReserve;
  m.excess = pr.distance + corridor_.robotRadius() - half;
  m.room = room;
  m.valid = true;
  return m;
}

Vec2 ReactivePushController::guardCorridor(Vec2 v, const RobotMargin& m, double speed) const {
  const double guard = p_.corridor_guard;
  if (m.margin >= guard) return v;
  const double k = std::clamp((guard - m.margin) / guard, 0.0, 1.0);
  const double outward = v.dot(m.n_out);
  if (outward > 0.0) v -= k * outward * m.n_out;
  if (m.margin < 0.0) v -= speed * std::min(1.0, -m.margin / guard) * m.n_out;
  return v;
}

SkillOutput ReactivePushController::step(const SkillInput& in) {
  SkillOutput out;
  out.state = state_;
  if (!ready_) {
    out.reason = "not reset";
    return out;
  }
  if (state_ == PushState::Done || state_ == PushState::Failed) return stopped(out, reason_);
  if (const WatchVerdict v = watchdog_.admit(in, goal_, p_); !v.go()) return halt(out, v);
  const Vec2 o = in.object;
  if (in.objectYawKnown()) {
    // [ours] The response model is held in the object's frame from its first
    // step on when the yaw is measured from the start (else in the world's).
    if (response_.evidence() == 0.0) body_frame_ = true;
    last_yaw_ = in.object_yaw;
  }

  const TargetPoint tp = selector_.select(o, fit_anywhere_);
  Vec2 t = tp.point;
  if (target_mode_ == TargetMode::FixedLookahead)
    t = corridor_.path().pointAt(tp.s_object + p_.lookahead_distance);
  if (!((t - o).norm() > 1e-9)) t = goal_;  // the object sits on its target: push to the goal
  out.target = t;
  // [ours] push_steer_gain: the push line points at T rotated about O.
  if (steer_ != 0.0) t = rotateAbout(t, o, steer_);

  // No progress: the object's remaining way has not dropped by
  // no_progress_min within no_progress_window. Remaining way = the arc length
  // left, or near the end (the object beside the goal) the distance to the goal.
  const double remaining = std::max(corridor_.path().length() - tp.s_object, (o - goal_).norm());
  if (const WatchVerdict v = watchdog_.progress(in.t, remaining, p_); !v.go()) return halt(out, v);
  // While a safety function holds the robot, no progress is possible: the
  // stall clock does not run (as the watchdog's no-progress clock).
  if (in.held && in.t > t_last_) {
    t_best_remaining_ += in.t - t_last_;
    room_latch_.hold(in.t - t_last_);
  }
  t_last_ = in.t;
  if (p_.stall_fit_time > 0.0) updateFitAnywhere(in.t, remaining);
  room_latch_.update(in.t, remaining);

  if (!isFinite(in.robot)) return stopped(out, "invalid input: robot pose is not finite");
  const Vec2 r = in.robot.position();
  const double r_obj =
      std::isfinite(in.object_radius) && in.object_radius > 0.0 ? in.object_radius : corridor_.objectRadius();
  const double contact = corridor_.robotRadius() + r_obj;
  const double dist = (r - o).norm();
  const double gap = dist - contact;

  if (state_ == PushState::Approach && gap <= p_.approach_distance) state_ = PushState::Push;
  const double alpha = dist > 1e-9 ? robotAngle(r, o, t) : kPi;
  out.alpha = alpha;
  if (state_ != PushState::Approach)
    learn(o, t, alpha, r, state_ == PushState::Push && gap <= p_.approach_distance + kContactSlack);
  fillAdaptation(out);

  const double gamma = have_gamma_ ? gamma_ : 0.0;
  double speed = p_.speed_modulation ? modulatedSpeed(p_.v_max, gamma_stats_.mu()) : p_.v_max;
  speed = goalSlowdownSpeed(speed, (o - goal_).norm(), p_.goal_slowdown_distance, p_.goal_slowdown_min_speed);

  // The robot's place in the corridor, for the [ours] corridor guard.
  RobotMargin margin = p_.corridor_guard > 0.0 ? robotMargin(r, tp.s_object) : RobotMargin{};
  // [ours] corridor_start_room: a robot put outside the corridor (behind the
  // path's round start) may stay as far out as it was put until it is first
  // inside, so it reaches the pushing pose behind the object (start_room.hpp).
  if (margin.valid && p_.corridor_start_room)
    margin.margin += std::max(0.0, start_room_.update(margin.excess) - margin.room);

  Vec2 v_o = Vec2::Zero();
  double psi = 0.0;
  const Vec2 v_push = pushDirection(alpha);
  Vec2 v_rel = relocateDirection(alpha);
  const double side = std::sin(alpha) < 0.0 ? -1.0 : 1.0;
  if (orbit_flip_side_ != 0.0 && side != orbit_flip_side_) orbit_flip_side_ = 0.0;  // came round
  if (p_.orbit_flip && margin.valid && orbit_flip_side_ == 0.0 && margin.margin < 0.5 * p_.corridor_guard &&
      objectToWorld(v_rel, o, t).dot(margin.n_out) > 0.0)
    orbit_flip_side_ = side;  // [ours] the short way round leaves the corridor: go the other way
  if (orbit_flip_side_ != 0.0) v_rel = -v_rel;
  const Vec2 v_comp = p_.compensation ? compensateDirection(gamma, gamma_stats_.mu()) : Vec2(Vec2::Zero());

  if (law_ == MotionLaw::Dipole) {
    v_o = dipoleDirection(alpha);
    psi = pushActivation(alpha, p_.mu_alpha0, p_.sigma_alpha0);  // only to label push / relocate
    speed = p_.dipole_gain * p_.v_max;
  } else {
    psi = alpha_stats_.activation(alpha);
    // [ours] push_align_gain where the robot fits beside the object (2 r_R +
    // r_O <= w/2), push_align_narrow_gain where it does not (alignGain); and
    // not round an object that does not go where it is pushed (a rail).
    const double align_gain = !railLike()
                                  ? alignGain(corridor_.widthAtArc(tp.s_object), corridor_.robotRadius(), r_obj,
                                              p_.push_align_gain, p_.push_align_narrow_gain)
                                  : 0.0;
    const Vec2 v_align = alignCorrection(alpha, align_gain);
    v_o = psi * (v_push + v_comp + v_align) + (1.0 - psi) * v_rel;
    if (p_.relocate_clearance > 0.0 && dist > 1e-9) {
      // [ours] relocating along the tangent while touching drags the object
      // along: steer the orbit out to relocate_clearance from its disc.
      const Vec2 radial(std::cos(alpha), std::sin(alpha));
      const double err = std::clamp((p_.relocate_clearance - gap) / p_.relocate_clearance, -1.0, 1.0);
      v_o += (1.0 - psi) * err * radial;
    }
    if (p_.approach_behind && state_ == PushState::Approach && dist > 1e-9) {
      // [ours] drive straight to the pushing pose behind the object; orbit
      // (outwards) first while the straight line would run into the object.
      const Vec2 pose = o + objectToWorld(Vec2(-(contact + 0.5 * p_.approach_distance), 0.0), o, t);
      Vec2 v_w = pose - r;
      if (std::cos(alpha) > -0.5 && dist < contact + 0.6)
        v_w = objectToWorld(v_rel, o, t) + 0.3 * (r - o) / dist;
      const Vec2 ex = objectToWorld(Vec2::UnitX(), o, t), ey = objectToWorld(Vec2::UnitY(), o, t);
      v_o = Vec2(v_w.dot(ex), v_w.dot(ey));
      speed = std::min(speed, (pose - r).norm());
    }
  }
  if (orbit_flip_side_ != 0.0 && psi >= 0.5) orbit_flip_side_ = 0.0;
  speed = std::max(speed, p_.v_min);
  out.psi_push = psi;
  out.v_push = objectToWorld(v_push, o, t);
  out.v_relocate = objectToWorld(v_rel, o, t);
  out.v_compensate = objectToWorld(v_comp, o, t);

  const double n = v_o.norm();
  Vec2 v_world = Vec2::Zero();
  if (n > 1e-9 && std::isfinite(n)) v_world = objectToWorld(v_o / n, o, t) * speed;
  if (margin.valid) {
    v_world = guardCorridor(v_world, margin, speed);
    if (v_world.norm() > speed) v_world *= speed / v_world.norm();  // never faster than V
  }
  out.speed = n > 1e-9 ? v_world.norm() : 0.0;
  if (p_.stall_flip_time > 0.0 && state_ != PushState::Approach && orbit_flip_side_ == 0.0) {
    // [ours] the corridor guard can cancel the whole relocation (the short
    // way round leads out of the corridor): a robot held below a quarter of V
    // this long relocates the other way round.
    if (out.speed >= 0.25 * speed || psi >= 0.5) {
      t_stall_ = in.t;
    } else if (p_.stall_flip_time > 0.0 && in.t - t_stall_ > p_.stall_flip_time) {
      orbit_flip_side_ = side;
      t_stall_ = in.t;
    }
  } else {
    t_stall_ = in.t;
  }
  const Vec2 v_robot = in.robot.rotateToLocal(v_world);

  const double face = dist > 1e-9 ? std::atan2(o.y() - r.y(), o.x() - r.x()) : in.robot.yaw;
  const double facing_error = angleDiff(face, in.robot.yaw);
  const double facing_rate = std::clamp(p_.heading_gain * facing_error, -p_.max_yaw_rate, p_.max_yaw_rate);
  // [ours] while pushing (the last tick's state), turn so the bumper drags the object back onto the line.
  const double wz = state_ == PushState::Push && have_gamma_
                        ? pushYawRate(gamma_, facing_error, facing_rate, p_.push_yaw_steer_gain,
                                      p_.push_yaw_steer_max, p_.push_yaw_window)
                        : facing_rate;
  out.cmd = Twist2{v_robot.x(), v_robot.y(), wz};
  if (!isFinite(out.cmd)) out.cmd = Twist2{};

  if (state_ != PushState::Approach) state_ = psi >= 0.5 ? PushState::Push : PushState::Relocate;
  out.state = state_;
  out.reason = toString(state_);
  reason_ = out.reason;
  return out;
}

}  // namespace cp::control
