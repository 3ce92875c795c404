#pragma once
// The oracle's model-predictive policy (`mpc` among the oracle's policies,
// eval/oracle_policies.hpp; the oracle itself is the search over them,
// eval/oracle_trial.hpp): a controller that reads the simulator's true
// object model and state and plans by rolling copies of the world forward
// (sampling-based model-predictive control). No robot could know what it
// knows (the object's mass, centre of mass, friction, rolling axis, its
// exact pose and velocity).
//
// It lives in eval, not in control, because it needs sim::World (control
// depends on core only and never sees the simulator), and only eval's trial
// runner holds the world it must read.
//
// Each plan (every `replan_period` s of the trial) rebuilds the world from
// the trial's world parameters, the object's spec and the true state (the
// poses and velocities of robot and object; the drive's setpoints follow the
// robot's velocity), then rolls each candidate forward for `horizon` seconds
// in closed loop and keeps the cheapest. A candidate is a push primitive: a
// push direction (from the object to the path's point `lookahead` ahead,
// turned by an offset) and a lateral offset of the push line from the true
// centre of mass; the robot blends pushing along that line with going round
// the object on a ring outside its disc, by its angle off the line behind
// the object (the paper's Eq. 4 with the primitive's direction). The cost: the object's distance at the end from
// where V_max would have taken it along the path, its distance from the
// path, how far the robot has to go round to push towards the path again
// (the short rollout's cost to go), and any excursion past the corridor edge.
// In the last 0.4 m of the path the push aims at the goal itself, the
// previous choice is also tried slower and shorter (then stopped, the object
// gliding on for a second of the rollout) and a "hold" candidate stops the
// robot, so the object can come to rest on the goal. Done once it
// rests within `done_tolerance`; "no progress" as the skill's
// (no_progress_window): a trial the oracle cannot finish ends like the others.
//
// Cost: about 16 normal trials per trial (6 candidates of 1.2 s every
// 0.5 s; eval/README.md, "The oracle").
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "control/params.hpp"
#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::eval {

/// The name `eval --controllers` knows the oracle by.
inline constexpr const char* kOracleName = "oracle";
inline constexpr double kForever = 1e300;

struct OracleParams {
  /// m: done once the object rests this close to the goal (makeTrialController:
  /// 0.9 x the judge's tolerance; a reference need not stop short of it).
  double done_tolerance = 0.09;
  double replan_period = 0.5;  ///< s of simulated time between plans
  double horizon = 1.2;        ///< s each candidate is rolled forward
  double lookahead = 0.5;      ///< m of path ahead of the object's projection: the push's aim
  /// rad, offsets of the push direction from the aim (the full set, tried
  /// around the previous plan's choice, see `local_search`).
  std::vector<double> direction_offsets{-0.8, -0.5, -0.25, 0.0, 0.25, 0.5, 0.8};
  /// The push line's offset from the centre of mass, in object radii.
  std::vector<double> lateral_offsets{-0.5, 0.0, 0.5};
  /// true: each plan tries the previous choice, its neighbours in each
  /// offset list, the plain push (0, 0) and hold; false: every pair.
  bool local_search = true;
  double clearance = 0.06;     ///< m kept to the object's disc while going round it
  /// rad: the width of the blend between pushing and going round, over the
  /// robot's angle off the push line behind the object (the paper's sigma).
  double behind_width = 0.6;
  double violation_weight = 30.0;  ///< cost per metre past the corridor edge (deepest over the rollout)
  double violation_cost = 3.0;     ///< cost of any excursion past the edge
  double off_path_weight = 1.0;    ///< cost per metre of the object's distance from the path at the end
  /// Cost per metre the robot still has to go at the end to push towards
  /// the aim again (round the object to behind it): the rollout's cost to go.
  double pose_weight = 1.0;
};

/// What the oracle spent, for the report of its cost.
struct OracleStats {
  std::uint64_t plans = 0;
  std::uint64_t rollouts = 0;
  double rollout_seconds = 0.0;  ///< simulated seconds rolled forward, over every rollout
};

class OracleController : public control::PushController {
 public:
  /// `truth` is the trial's world (read, never changed) and must outlive the
  /// controller; `object` the spec the world was built from.
  OracleController(const sim::World& truth, const sim::ObjectSpec& object, const control::SkillParams& skill,
                   OracleParams params = {});
  ~OracleController() override;
  void reset(const Corridor& corridor, const Vec2& goal) override;
  control::SkillOutput step(const control::SkillInput& in) override;
  std::string name() const override { return kOracleName; }
  const OracleStats& stats() const { return stats_; }

  /// One push primitive (see the file comment); hold: the robot stopped.
  struct Candidate {
    double direction = 0.0;  ///< rad off the aim
    double lateral = 0.0;    ///< object radii off the centre of mass
    bool hold = false;
    double speed = 1.0;      ///< share of V_max (near the goal a half-speed push is tried too)
    double push_for = kForever;  ///< s of pushing, then the robot stops (short final pushes)
  };

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OracleStats stats_;
};

/// The controller of one eval trial: an oracle policy ("oracle:<policy>",
/// eval/oracle_policies.hpp), the model-predictive policy for `oracle`
/// itself (runTrial searches the policies instead, eval/oracle_trial.hpp),
/// both on `truth` (done within 0.9 x `judge_tolerance`, m), or
/// control::makeController's (cp::InputError for an unknown name).
std::unique_ptr<control::PushController> makeTrialController(const std::string& name,
                                                              const control::SkillParams& skill,
                                                              const sim::World& truth, const sim::ObjectSpec& object,
                                                              double judge_tolerance);

/// control::controllerNames() and the oracle.
std::vector<std::string> evalControllerNames();

/// Whether the oracle is among `controllers`.
bool runsOracle(const std::vector<std::string>& controllers);

/// cp::InputError naming --controllers and the valid names for an unknown one.
void requireEvalController(const std::string& name);

}  // namespace cp::eval
