#include "control/skill_watchdog.hpp"

#include <cmath>
#include <limits>

namespace cp::control {

namespace {
WatchVerdict verdict(WatchVerdict::Kind k, std::string reason) { return WatchVerdict{k, std::move(reason)}; }
}  // namespace

void SkillWatchdog::reset() { *this = SkillWatchdog{}; }

WatchVerdict SkillWatchdog::admit(const SkillInput& in, const Vec2& goal, const SkillParams& p) {
  using K = WatchVerdict::Kind;
  if (!std::isfinite(in.t)) return verdict(K::Hold, "invalid input: time is not finite");
  if (!started_) {
    started_ = true;
    t_start_ = t_last_seen_ = t_progress_ = t_last_ = in.t;
  }
  // Held still from outside: the no-progress clock stops meanwhile.
  if (in.held && in.t > t_last_) t_progress_ += in.t - t_last_;
  t_last_ = in.t;
  if (in.t - t_start_ > p.timeout) return verdict(K::Fail, "timeout");
  if (!in.object_visible || !isFinite(in.object)) {
    if (in.t - t_last_seen_ > p.object_lost_timeout) return verdict(K::Fail, "object lost");
    return verdict(K::Hold, in.object_visible ? "invalid input: object position is not finite" : "object not visible");
  }
  t_last_seen_ = in.t;
  const double d_goal = (in.object - goal).norm();
  if (d_goal <= p.goal_tolerance - p.done_margin) return verdict(K::Done, "delivered");
  if (nearGoalStalled(in.t, d_goal, p.goal_tolerance, p.done_stall_time, best_goal_, t_best_goal_))
    return verdict(K::Done, "delivered");
  return {};
}

bool nearGoalStalled(double t, double d_goal, double tolerance, double stall_time, double& best, double& t_best) {
  if (!(stall_time > 0.0) || !(d_goal <= tolerance)) {
    best = std::numeric_limits<double>::infinity();  // outside: the clock starts again on coming in
    return false;
  }
  if (d_goal < best - kDoneStallProgress || !std::isfinite(best)) {
    best = d_goal;
    t_best = t;
    return false;
  }
  return t - t_best > stall_time;
}

WatchVerdict SkillWatchdog::progress(double t, double remaining, const SkillParams& p) {
  if (remaining < best_remaining_ - p.no_progress_min) {
    best_remaining_ = remaining;
    t_progress_ = t;
  } else if (t - t_progress_ > p.no_progress_window) {
    return verdict(WatchVerdict::Kind::Fail, "no progress");
  }
  return {};
}

}  // namespace cp::control
