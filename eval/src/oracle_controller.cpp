#include "eval/oracle_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/controller_factory.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "eval/oracle_policies.hpp"

namespace cp::eval {

namespace {

constexpr double kTick = 1.0 / 30.0;        // s, the rollout's control period (eval's 30 Hz)
constexpr double kStillSpeed = 0.03;        // m/s: an object slower than this has come to rest
constexpr double kGlideRange = 0.3;         // m before the goal where the object's speed counts as overshoot
constexpr double kFinalRange = 0.4;         // m of path left: the final push, where short and slow pushes are tried too
constexpr double kAimAtGoalFrom = 0.05;     // m: closer than this the final push aims along the path
constexpr double kFinalSettle = 1.0;        // s the final push's rollouts go on with the robot stopped (the glide)
constexpr double kViolationSlack = 0.005;   // m, the judge's tolerance
constexpr int kFullSearchEvery = 8;         // plans: every candidate pair, not only the neighbours

Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

Vec2 rotated(const Vec2& v, double a) { return Pose2{0.0, 0.0, a}.rotateToWorld(v); }

/// The true state of robot and object in a world.
struct BodyState {
  Pose2 robot;
  Twist2 robot_velocity;  ///< robot frame
  Pose2 object;           ///< body origin
  Twist2 object_velocity;  ///< body origin, world frame, and yaw rate
};

BodyState stateOf(const sim::World& w) {
  return {w.robotPose(), w.robotVelocity(), w.objectPose(), w.objectVelocityWorld()};
}

}  // namespace

struct OracleController::Impl {
  const sim::World& truth;
  sim::ObjectSpec object;     // as given to the trial's world (the copies finalise it again)
  sim::ObjectSpec finalized;  // the world's own (centre of mass, bounding circle in the body frame)
  control::SkillParams skill;
  OracleParams params;
  Corridor corridor;
  Vec2 goal = Vec2::Zero();
  double robot_radius = 0.0;

  bool planned = false;
  double next_plan_t = 0.0;
  int plans = 0;
  std::size_t best_direction = 0, best_lateral = 0;
  Candidate current;
  double current_since = 0.0;  // s, world time of the plan that chose it

  double best_remaining = std::numeric_limits<double>::infinity();  // m of path left, the best so far
  double progress_t = 0.0;                                        // when it last improved by no_progress_min

  Impl(const sim::World& w, const sim::ObjectSpec& o, const control::SkillParams& s, OracleParams p)
      : truth(w), object(o), finalized(w.object()), skill(s), params(std::move(p)),
        robot_radius(w.params().robot_radius) {
    if (params.direction_offsets.empty()) params.direction_offsets = {0.0};
    if (params.lateral_offsets.empty()) params.lateral_offsets = {0.0};
    best_direction = nearestIndex(params.direction_offsets, 0.0);
    best_lateral = nearestIndex(params.lateral_offsets, 0.0);
  }

  static std::size_t nearestIndex(const std::vector<double>& v, double x) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if (std::abs(v[i] - x) < std::abs(v[best] - x)) best = i;
    return best;
  }

  Vec2 centreOf(const Pose2& object_pose) const { return object_pose.transformToWorld(finalized.bounding_centre); }
  Vec2 massCentreOf(const Pose2& object_pose) const { return object_pose.transformToWorld(finalized.com_offset); }

  /// Metres of path left from the object's projection, and its distance from the path.
  void pathStanding(const Vec2& c, double& remaining, double& off_path) const {
    const PathProjection pr = corridor.path().project(c);
    remaining = corridor.path().length() - pr.s;
    off_path = pr.distance;
  }

  /// The unit direction from the object at `c` to the path's point
  /// `lookahead` ahead of its projection; past the goal the path goes on
  /// straight along its last tangent, so near the goal the aim stays as far
  /// ahead and its direction does not swing round.
  Vec2 aimDirection(const Vec2& c) const {
    const Path& path = corridor.path();
    const PathProjection pr = path.project(c);
    // The final push aims at the goal itself (an object beside or past it
    // is pushed back), until it is nearly there.
    const Vec2 to_goal = goal - c;
    if (path.length() - pr.s < kFinalRange && to_goal.norm() > kAimAtGoalFrom) return to_goal.normalized();
    const double s_aim = pr.s + params.lookahead;
    const Vec2 aim = s_aim <= path.length() ? path.pointAt(s_aim)
                                            : Vec2(path.back() + (s_aim - path.length()) * path.tangentAt(path.length()));
    const Vec2 dir = aim - c;
    return dir.norm() > 1e-6 ? Vec2(dir.normalized()) : path.tangentAt(pr.s);
  }

  /// The push primitive's command (robot frame) in state `s`.
  Twist2 command(const Candidate& cand, const BodyState& s) const {
    if (cand.hold) return {};
    const Vec2 c = centreOf(s.object);
    const Vec2 m = massCentreOf(s.object);
    const Vec2 p = s.robot.position();
    const double R = finalized.bounding_radius;
    const double r = robot_radius;
    const double v_max = skill.v_max * cand.speed;

    const Vec2 u = rotated(aimDirection(c), cand.direction);
    const Vec2 n = perp(u);
    const Vec2 q = m + cand.lateral * R * n;  // a point of the push line

    // The paper's blend (Eq. 4) for this primitive: push along u when the
    // robot is behind the push line's point, go round the object on a ring
    // outside its disc otherwise, and a mix between.
    const Vec2 rq = p - q;
    const double behind_error = wrapAngle(std::atan2(-u.y(), -u.x()) - std::atan2(rq.y(), rq.x()));
    const double psi = std::exp(-(behind_error * behind_error) / (params.behind_width * params.behind_width));
    const Vec2 rc = p - c;
    const double d = rc.norm();
    const Vec2 radial = d > 1e-9 ? Vec2(rc / d) : Vec2(-u);
    const double ring = R + r + params.clearance;
    const Vec2 tangent = (behind_error > 0.0 ? 1.0 : -1.0) * perp(radial);
    Vec2 orbit = tangent + 3.0 * (ring - d) * radial;
    orbit = orbit.norm() > 1e-9 ? Vec2(orbit.normalized()) : tangent;
    Vec2 v = psi * u + (1.0 - psi) * orbit;
    v = v.norm() > 1e-9 ? Vec2(v_max * v.normalized()) : Vec2::Zero();
    if (v.norm() > v_max) v *= v_max / v.norm();
    const Vec2 local = s.robot.rotateToLocal(v);
    return {local.x(), local.y(), 0.0};
  }

  /// How far the robot has to go to push the object towards the aim again:
  /// round the ring outside its disc to the point behind it, and from where
  /// it is to that ring (m). The rollouts are short, this is their cost to go:
  /// without it a push from the side that drives the object off the path
  /// beats going round first.
  double pushPoseDistance(const BodyState& s) const {
    const Vec2 c = centreOf(s.object);
    const Vec2 dir = aimDirection(c);
    const Vec2 rc = s.robot.position() - c;
    const double ring = finalized.bounding_radius + robot_radius + params.clearance;
    const double angle = std::abs(wrapAngle(std::atan2(-dir.y(), -dir.x()) - std::atan2(rc.y(), rc.x())));
    return ring * angle + std::max(0.0, rc.norm() - ring);
  }

  /// A copy of the true world now: rebuilt from the trial's parameters, the
  /// object and the bodies' poses and velocities. A robot resting against the
  /// object (Box2D lets it sink a few millimetres; a heavy concave object
  /// pressed by the robot, 12 mm measured) is moved back out first, 2 mm a
  /// step up to 5 cm: the world refuses overlapping starts.
  sim::World copyOfTruth(const BodyState& s) const {
    Pose2 robot = s.robot;
    const Vec2 away = robot.position() - centreOf(s.object);
    const Vec2 out = away.norm() > 1e-9 ? Vec2(away.normalized()) : Vec2::UnitX();
    for (int attempt = 0;; ++attempt) {
      try {
        sim::World w(truth.params(), object, truth.map(), robot, s.object, 0);
        w.setRobotVelocity(s.robot_velocity);
        w.setObjectVelocity({s.object_velocity.vx, s.object_velocity.vy}, s.object_velocity.wz);
        return w;
      } catch (const InputError&) {
        if (attempt >= 25) throw;
        robot.x += 0.002 * out.x();
        robot.y += 0.002 * out.y();
      }
    }
  }

  /// The cost of a candidate rolled forward from `start` (lower is better).
  double rollout(const Candidate& cand, const BodyState& start, const Vec2& carrot, bool final,
                 OracleStats& stats) const {
    sim::World w = copyOfTruth(start);
    const double R = finalized.bounding_radius;
    const double horizon = params.horizon + (final ? kFinalSettle : 0.0);
    const double robot_allowed = std::max(0.0, corridor.violation(start.robot.position(), robot_radius));
    const double object_allowed = std::max(0.0, corridor.violation(centreOf(start.object), R));
    double worst = 0.0;
    const int ticks = std::max(1, static_cast<int>(std::lround(horizon / kTick)));
    for (int k = 0; k < ticks; ++k) {
      w.setCommand(k * kTick < cand.push_for ? command(cand, stateOf(w)) : Twist2{});
      w.step(kTick);
      worst = std::max(worst, corridor.violation(w.robotPose().position(), robot_radius) - robot_allowed);
      worst = std::max(worst, corridor.violation(w.objectCentre(), R) - object_allowed);
    }
    ++stats.rollouts;
    stats.rollout_seconds += ticks * kTick;
    double remaining = 0.0, off_path = 0.0;
    pathStanding(w.objectCentre(), remaining, off_path);
    double cost = (w.objectCentre() - carrot).norm() + params.off_path_weight * off_path;
    cost += params.pose_weight * pushPoseDistance(stateOf(w));
    if (remaining < kGlideRange) {
      const Twist2 v = w.objectVelocityWorld();
      cost += std::hypot(v.vx, v.vy) * 1.0;  // what it still glides, past or short of the goal
    }
    if (worst > kViolationSlack) cost += params.violation_cost + params.violation_weight * worst;
    return cost;
  }

  void plan(const BodyState& s, OracleStats& stats) {
    ++stats.plans;
    const std::size_t nd = params.direction_offsets.size(), nl = params.lateral_offsets.size();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    auto add = [&](std::size_t i, std::size_t j) {
      if (i >= nd || j >= nl) return;
      if (std::find(pairs.begin(), pairs.end(), std::make_pair(i, j)) == pairs.end()) pairs.emplace_back(i, j);
    };
    if (!params.local_search || plans % kFullSearchEvery == 0) {
      for (std::size_t i = 0; i < nd; ++i)
        for (std::size_t j = 0; j < nl; ++j) add(i, j);
    } else {
      add(best_direction, best_lateral);
      add(best_direction + 1, best_lateral);
      if (best_direction > 0) add(best_direction - 1, best_lateral);
      add(best_direction, best_lateral + 1);
      if (best_lateral > 0) add(best_direction, best_lateral - 1);
      add(nearestIndex(params.direction_offsets, 0.0), nearestIndex(params.lateral_offsets, 0.0));
    }
    ++plans;
    double remaining = 0.0, off_path = 0.0;
    pathStanding(centreOf(s.object), remaining, off_path);
    const bool final = remaining < kFinalRange;
    // Where the object should be at the horizon's end: on the path, as far
    // ahead as V_max takes it plus the aim's lookahead (the goal at most).
    const PathProjection pr = corridor.path().project(centreOf(s.object));
    const double carrot_s = pr.s + skill.v_max * params.horizon + params.lookahead;
    const Vec2 carrot = carrot_s >= corridor.path().length() ? goal : corridor.path().pointAt(carrot_s);

    double best_cost = std::numeric_limits<double>::infinity();
    Candidate best;
    auto consider = [&](const Candidate& c, std::size_t i, std::size_t j) {
      const double cost = rollout(c, s, carrot, final, stats);
      if (cost < best_cost) {
        best_cost = cost;
        best = c;
        if (!c.hold) best_direction = i, best_lateral = j;
      }
    };
    if (final) {
      // The final push: the previous choice, also slower and shorter (then
      // stopped, the object gliding on), so it can end at rest on the goal.
      const std::size_t i = best_direction, j = best_lateral;
      for (double speed : {1.0, 0.5})
        for (double push_for : {0.3, 0.8, kForever})
          consider(Candidate{params.direction_offsets[i], params.lateral_offsets[j], false, speed, push_for}, i, j);
      const std::size_t i0 = nearestIndex(params.direction_offsets, 0.0), j0 = nearestIndex(params.lateral_offsets, 0.0);
      consider(Candidate{params.direction_offsets[i0], params.lateral_offsets[j0], false, 1.0, kForever}, i0, j0);
    } else {
      for (const auto& [i, j] : pairs)
        consider(Candidate{params.direction_offsets[i], params.lateral_offsets[j], false, 1.0, kForever}, i, j);
    }
    // Holding still is a choice only for the final push: elsewhere it would
    // be a way to wait for ever whenever every push looks worse at first.
    if (final) consider(Candidate{0.0, 0.0, true, 1.0, kForever}, best_direction, best_lateral);
    current = best;
    current_since = truth.time();
    current = best;
  }
};

OracleController::OracleController(const sim::World& truth, const sim::ObjectSpec& object,
                                   const control::SkillParams& skill, OracleParams params)
    : impl_(std::make_unique<Impl>(truth, object, skill, std::move(params))) {}

OracleController::~OracleController() = default;

void OracleController::reset(const Corridor& corridor, const Vec2& goal) {
  Impl& m = *impl_;
  m.corridor = corridor;
  m.goal = goal;
  m.planned = false;
  m.plans = 0;
  m.best_remaining = std::numeric_limits<double>::infinity();
  m.best_direction = Impl::nearestIndex(m.params.direction_offsets, 0.0);
  m.best_lateral = Impl::nearestIndex(m.params.lateral_offsets, 0.0);
  m.current = Candidate{};
}

control::SkillOutput OracleController::step(const control::SkillInput& in) {
  Impl& m = *impl_;
  control::SkillOutput out;
  out.state = control::PushState::Push;
  const BodyState s = stateOf(m.truth);
  const Vec2 c = m.centreOf(s.object);
  const double to_goal = (c - m.goal).norm();
  const double t = std::isfinite(in.t) ? in.t : m.truth.time();
  out.target = m.goal;

  if (to_goal <= m.params.done_tolerance) {
    // At the goal: wait, the robot stopped, until the object has come to rest.
    out.reason = "settling";
    if (std::hypot(s.object_velocity.vx, s.object_velocity.vy) < kStillSpeed) {
      out.state = control::PushState::Done;
      out.reason = "delivered";
    }
    return out;
  }
  double remaining = 0.0, off_path = 0.0;
  m.pathStanding(c, remaining, off_path);
  if (!m.planned) m.progress_t = t;
  if (remaining < m.best_remaining - m.skill.no_progress_min) {
    m.best_remaining = remaining;
    m.progress_t = t;
  } else if (t - m.progress_t > m.skill.no_progress_window) {
    out.state = control::PushState::Failed;
    out.reason = "no progress";
    return out;
  }
  if (!m.planned || t >= m.next_plan_t) {
    m.plan(s, stats_);
    m.planned = true;
    m.next_plan_t = t + m.params.replan_period - 1e-9;
  }
  out.cmd = m.truth.time() - m.current_since < m.current.push_for ? m.command(m.current, s) : Twist2{};
  out.speed = std::hypot(out.cmd.vx, out.cmd.vy);
  out.reason = m.current.hold ? "hold" : "push";
  return out;
}

std::unique_ptr<control::PushController> makeTrialController(const std::string& name,
                                                              const control::SkillParams& skill,
                                                              const sim::World& truth, const sim::ObjectSpec& object,
                                                              double judge_tolerance) {
  if (isOraclePolicy(name))
    return makeOraclePolicy(name.substr(std::string(kOraclePolicyPrefix).size()), skill, truth, object,
                            judge_tolerance);
  if (name == kOracleName) {
    OracleParams params;
    params.done_tolerance = 0.9 * judge_tolerance;
    return std::make_unique<OracleController>(truth, object, skill, params);
  }
  return control::makeController(name, skill);
}

std::vector<std::string> evalControllerNames() {
  std::vector<std::string> names = control::controllerNames();
  names.emplace_back(kOracleName);
  return names;
}

bool runsOracle(const std::vector<std::string>& controllers) {
  return std::find(controllers.begin(), controllers.end(), kOracleName) != controllers.end();
}

void requireEvalController(const std::string& name) {
  if (name == kOracleName) return;
  try {
    control::makeController(name, control::SkillParams{});
  } catch (const InputError&) {
    std::string valid;
    for (const auto& n : evalControllerNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("--controllers: unknown controller '" + name + "' (valid: " + valid + ")");
  }
}

}  // namespace cp::eval
