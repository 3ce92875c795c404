#pragma once
// The interface every pushing controller implements (the paper's skill and
// the baselines), so the simulator loop, the evaluation and the live app
// drive them all the same way.
#include <cmath>
#include <string>

#include "core/corridor.hpp"
#include "core/geometry.hpp"
#include "core/telemetry.hpp"

namespace cp::control {

enum class PushState { Approach, Push, Relocate, Done, Failed };

/// "approach" | "push" | "relocate" | "done" | "failed" (telemetry.csv's state column).
const char* toString(PushState s);

/// One tick of perception, in the world frame.
struct SkillInput {
  double t = 0.0;            ///< monotonic time, s
  cp::Pose2 robot;           ///< robot pose
  cp::Vec2 object = cp::Vec2::Zero();  ///< object centre
  double object_radius = 0.0;          ///< bounding radius; <= 0 or non-finite: the corridor's
  bool object_visible = true;          ///< false while perception does not see the object
  /// rad, the object's yaw (its tag's, or the simulator's sensing) when
  /// perception measures it; NaN when it does not (objectYawKnown()). With
  /// it, `ours` learns the object's response in the object's own frame.
  double object_yaw = kNaN;
  bool objectYawKnown() const { return std::isfinite(object_yaw); }
  /// True while a safety function outside the skill holds the robot still
  /// (the collision monitor, for a person in the way): the no-progress
  /// clock does not run, as no progress is possible.
  bool held = false;
};

/// One tick of the skill: the command and everything worth recording.
/// Values that are unknown this tick are NaN (written as empty cells).
struct SkillOutput {
  cp::Twist2 cmd;            ///< robot frame; always finite; zero in Done/Failed
  PushState state = PushState::Approach;
  std::string reason;        ///< why the state is what it is (failure reason, "delivered", ...)
  cp::Vec2 target = cp::Vec2::Constant(kNaN);  ///< target point T (world)
  double alpha = kNaN;       ///< angle TOR at O, (-pi, pi], pi = robot behind the object
  double gamma = kNaN;       ///< last measured object motion error (Eq. 5), signed, CCW positive
  double mu_alpha = kNaN, sigma_alpha = kNaN, mu_gamma = kNaN;
  double psi_push = kNaN;    ///< push activation in [0, 1]
  double speed = kNaN;       ///< V of Eq. 7 (m/s) actually commanded
  cp::Vec2 v_push = cp::Vec2::Constant(kNaN);        ///< world frame, for drawing
  cp::Vec2 v_relocate = cp::Vec2::Constant(kNaN);    ///< world frame
  cp::Vec2 v_compensate = cp::Vec2::Constant(kNaN);  ///< world frame
  /// What the controller learned of the object's response, in the object's
  /// own frame (NaN for one that learns none, or before its first pushed
  /// step): the axis the object's motions kept (rad, (-pi/2, pi/2]), how
  /// consistently (0..1), and whether it is told a rail (1) or not (0).
  double learned_axis = kNaN, learned_consistency = kNaN, learned_rail = kNaN;
};

class PushController {
 public:
  virtual ~PushController() = default;
  /// Starts a new push along `corridor` to `goal` (forgets everything learned).
  virtual void reset(const cp::Corridor& corridor, const cp::Vec2& goal) = 0;
  /// One control tick. Never throws on bad numbers: NaN/inf input gives a
  /// zero command and a defined state.
  virtual SkillOutput step(const SkillInput& in) = 0;
  virtual std::string name() const = 0;
};

/// Copies the skill's part of a telemetry row (target, alpha, gamma, mu/sigma,
/// psi, cmd, state); the caller fills t, robot and object.
void fillTelemetry(const SkillOutput& out, cp::TelemetryRow& row);

}  // namespace cp::control
