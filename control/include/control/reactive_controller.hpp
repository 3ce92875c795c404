#pragma once
// The paper's pushing skill (Sec. IV-V) with its push state machine, and the
// variants the evaluation compares (one class, configured by the factory):
// the motion law (paper blend | dipole field) and the target (Eq. 1-2 | fixed lookahead).
#include <string>

#include "control/adaptation.hpp"
#include "control/object_response.hpp"
#include "control/params.hpp"
#include "control/push_controller.hpp"
#include "control/skill_watchdog.hpp"
#include "control/stall_latch.hpp"
#include "control/start_room.hpp"
#include "control/target_point.hpp"

namespace cp::control {

enum class MotionLaw { PaperBlend, Dipole };
enum class TargetMode { CostFunction, FixedLookahead };

class ReactivePushController : public PushController {
 public:
  ReactivePushController(std::string name, const SkillParams& p, MotionLaw law = MotionLaw::PaperBlend,
                         TargetMode target = TargetMode::CostFunction);

  void reset(const Corridor& corridor, const Vec2& goal) override;
  SkillOutput step(const SkillInput& in) override;
  std::string name() const override { return name_; }

  const SkillParams& params() const { return p_; }
  PushState state() const { return state_; }
  /// [ours] What the skill learned of the object's response (response_rail_gate).
  const ObjectResponse& response() const { return response_; }
  /// [ours] rad: the frame the response model is held in, the object's last
  /// measured yaw while perception measures it (SkillInput::object_yaw), else
  /// 0 (the world frame). The easy axis in the world: response().axisAngle() + this.
  double responseFrameYaw() const { return body_frame_ ? last_yaw_ : 0.0; }
  /// [ours] What the skill learned of a rail's rolling axis, in the object's
  /// frame (learned with response_rail_gate while the yaw is measured; the
  /// telemetry's learned_axis, learned_consistency, learned_rail).
  const RollingAxis& rollingAxis() const { return rolling_; }
  /// [ours] rad: the push line's rotation off O->T this tick (push_steer_gain).
  double steer() const { return steer_; }

 private:
  SkillOutput stopped(SkillOutput out, const std::string& reason) const;
  /// Stops the tick on the watchdog's verdict (Done and Fail end the push).
  SkillOutput halt(SkillOutput out, const WatchVerdict& v);
  void learn(const Vec2& object, const Vec2& target, double alpha, const Vec2& robot, bool pushing);
  /// [ours] One pushed step into the response models: push and motion (world), the frame's yaw at the step's ends.
  void learnResponse(const Vec2& push, const Vec2& moved, double yaw0, double yaw1);
  void fillAdaptation(SkillOutput& out) const;
  /// [ours] The response models are learned (response_rail_gate uses them).
  bool responseOn() const { return p_.response_rail_gate; }
  /// [ours] Is the object a rail (the object does not go where it is pushed)?
  /// The response model's verdict with response_rail_gate, else the last pushSlip's.
  bool railLike() const;
  /// [ours] stall_fit_time: turns the fitting fallback on after no progress, off after some.
  void updateFitAnywhere(double t, double remaining);
  /// [ours] How far the robot's disc is from the (guarded) corridor edge, and the outward normal.
  struct RobotMargin {
    bool valid = false;
    double margin = 0.0;
    Vec2 n_out = Vec2::Zero();
    double excess = 0.0;  ///< m: how far the robot's disc lies past the edge (<= 0: inside)
    double room = 0.0;    ///< m: the room past the edge the margin already gives (guardRoom)
  };
  RobotMargin robotMargin(const Vec2& robot, double s_object) const;
  Vec2 guardCorridor(Vec2 v_world, const RobotMargin& m, double speed) const;

  std::string name_;
  SkillParams p_;
  MotionLaw law_;
  TargetMode target_mode_;

  bool ready_ = false;
  Corridor corridor_;
  Vec2 goal_ = Vec2::Zero();
  TargetPointSelector selector_;
  AlphaGaussian alpha_stats_;
  GammaMean gamma_stats_;

  PushState state_ = PushState::Approach;
  std::string reason_;
  SkillWatchdog watchdog_;

  // Motion error measurement: from a reference object position (and the
  // target of that moment) to the first position at least
  // adapt_min_displacement away; alphas in between are averaged.
  bool ref_valid_ = false;
  Vec2 ref_object_ = Vec2::Zero(), ref_target_ = Vec2::Zero();
  double alpha_dev_sum_ = 0.0;
  int alpha_count_ = 0;
  double gamma_ = 0.0;
  bool have_gamma_ = false;
  double prev_abs_gamma_ = 0.0;
  double orbit_flip_side_ = 0.0;  // [ours] != 0: relocating the long way round, from this side
  double t_stall_ = 0.0;          // [ours] last time the robot moved at >= V/4 (stall_flip_time)
  bool fit_anywhere_ = false;     // [ours] no progress: the fitting fallback anywhere (stall_fit_time)
  double best_remaining_ = 1e300; // [ours] m, the least remaining way since the last progress
  double t_best_remaining_ = 0.0; // [ours] s, when it was reached (moved on by the time held)
  double t_last_ = 0.0;           // [ours] s, the last tick's time
  StallLatch room_latch_;         // [ours] stuck stall_room_time: the guard's room past the edge granted
  StartRoom start_room_;          // [ours] the room the robot keeps from where it was put (corridor_start_room)
  double steer_ = 0.0;            // [ours] rad: the push line's rotation off O->T (push_steer_gain)
  double ref_steer_ = 0.0;        // [ours] that rotation when the current gamma measurement began
  double slip_ = 0.0;             // [ours] rad: the last measured motion against the robot's push direction
  ObjectResponse response_;       // [ours] the object's learned response to pushes (response_rail_gate)
  Vec2 push_dir_sum_ = Vec2::Zero();  // [ours] sum of the unit push directions R->O over the measurement
  int push_ticks_ = 0;            // [ours] ticks of the measurement in contact and pushing
  bool body_frame_ = false;       // [ours] the response model is in the object's frame (its yaw is measured)
  double last_yaw_ = 0.0;         // [ours] rad, the object's last measured yaw
  double ref_yaw_ = 0.0;          // [ours] rad, responseFrameYaw() when the current measurement began
  RollingAxis rolling_;           // [ours] a rail's rolling axis, object frame (the telemetry's learned_axis)
};

}  // namespace cp::control
