#pragma once
// The paper's pushing skill (Sec. IV-V) with its push state machine, and the
// variants the evaluation compares (one class, configured by the factory):
// the motion law (paper blend | dipole field) and the target (Eq. 1-2 | fixed lookahead).
#include <string>

#include "control/adaptation.hpp"
#include "control/bearing_response.hpp"
#include "control/object_response.hpp"
#include "control/params.hpp"
#include "control/push_controller.hpp"
#include "control/rail_drive.hpp"
#include "control/rail_steer.hpp"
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
  /// [ours] What the skill learned of the object's response (response_max_offset).
  const ObjectResponse& response() const { return response_; }
  const RotationResponse& rotation() const { return rotation_; }
  /// [ours] The response keyed by the contact bearing (response_bearing_push), in the object's frame.
  const BearingResponse& bearingResponse() const { return bearing_; }
  /// [ours] rad, object frame: the contact bearing chosen (NaN before the first choice).
  double chosenBearing() const { return bearing_goal_; }
  /// [ours] rad: the frame the response model is held in, the object's last
  /// measured yaw while perception measures it (SkillInput::object_yaw), else
  /// 0 (the world frame). The easy axis in the world: response().axisAngle() + this.
  double responseFrameYaw() const { return body_frame_ ? last_yaw_ : 0.0; }
  /// [ours] What the skill learned of a rail's rolling axis (rail_steer_gain), in the object's frame.
  const RollingAxis& rollingAxis() const { return rolling_; }
  /// [ours] rail_steer_gain steered the push line this tick.
  bool railSteering() const { return rail_steering_; }
  /// [ours] rail_drive_lookahead drove the rail this tick (along its axis, the push line shifted).
  bool railDriving() const { return rail_driving_; }
  /// [ours] What the skill learned of a rail's turn against the push line's shift (rail_drive_lookahead).
  const TurnPerShift& turnPerShift() const { return turn_shift_; }
  /// [ours] rad: the push line's rotation off O->T this tick (push_steer_gain, response_*).
  double steer() const { return steer_; }

 private:
  SkillOutput stopped(SkillOutput out, const std::string& reason) const;
  /// Stops the tick on the watchdog's verdict (Done and Fail end the push).
  SkillOutput halt(SkillOutput out, const WatchVerdict& v);
  void learn(const Vec2& object, const Vec2& target, double alpha, const Vec2& robot, bool pushing);
  /// [ours] One pushed step into the response models: push and motion (world), the frame's yaw at the step's ends.
  void learnResponse(const Vec2& push, const Vec2& moved, double yaw0, double yaw1);
  void fillAdaptation(SkillOutput& out) const;
  /// [ours] The response model is learned and used (response_max_offset or response_turn_distance).
  bool responseOn() const {
    return p_.response_max_offset > 0.0 || p_.response_turn_distance > 0.0 || p_.response_rail_gate ||
           p_.response_bearing_push || p_.rail_steer_gain > 0.0 || p_.rail_drive_lookahead > 0.0 ||
           p_.rail_align_turn > 0.0;
  }
  /// [ours] response_bearing_push: the push line's rotation off O->T (`ot`) to the bearing chosen.
  double bearingSteer(const Vec2& robot, const Vec2& object, const Vec2& ot, double t);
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
  ObjectResponse response_;       // [ours] the object's learned response to pushes (response_max_offset)
  Vec2 push_dir_sum_ = Vec2::Zero();  // [ours] sum of the unit push directions R->O over the measurement
  RotationResponse rotation_;     // [ours] how its motion turns against the push's angle to it
  bool have_prev_motion_ = false; // [ours] the last measurement was a push (its direction below)
  double prev_motion_ = 0.0;      // [ours] rad: that measurement's motion direction
  int push_ticks_ = 0;            // [ours] ticks of the measurement in contact and pushing
  bool body_frame_ = false;       // [ours] the response model is in the object's frame (its yaw is measured)
  double last_yaw_ = 0.0;         // [ours] rad, the object's last measured yaw
  double ref_yaw_ = 0.0;          // [ours] rad, responseFrameYaw() when the current measurement began
  BearingResponse bearing_;       // [ours] the response keyed by the contact bearing (response_bearing_push)
  double bearing_goal_ = kNaN;    // [ours] rad, object frame: the bearing chosen to push from
  double t_bearing_ = 0.0;        // [ours] s, when it was chosen
  bool bearing_learned_ = false;  // [ours] a step was learned since (choose again)
  RollingAxis rolling_;           // [ours] a rail's rolling axis, object frame (rail_steer_gain)
  bool rail_steering_ = false;    // [ours] rail_steer_gain steers the push line
  bool rail_rolling_ = false;     // [ours] and the rail is pushed along its axis (not turned first)
  double rolling_dir_ = kNaN;     // [ours] rad, world: the way along its axis the rail is pushed
  bool rail_told_ = false;        // [ours] RollingAxis told a rail (held while its motions keep one line)
  bool rail_driving_ = false;     // [ours] rail_drive_lookahead drives it this tick
  double drive_dir_ = kNaN;       // [ours] rad, world: the way along its axis it is driven
  double drive_shift_ = 0.0;      // [ours] m: this tick's shift of the push line to the left of drive_dir_
  double drive_shift_sum_ = 0.0;  // [ours] the sum of those shifts over the measurement
  int drive_ticks_ = 0;           // [ours] the measurement's ticks driven
  TurnPerShift turn_shift_;       // [ours] the rail's learned turn per metre against the shift
  bool align_told_ = false;       // [ours] rail_align_turn: a rail told (held while its motions keep one line)
  bool aligning_ = false;         // [ours] rail_align_turn steers the push this tick
  bool align_turning_ = false;    // [ours] and turns the rail (else drives it along its axis)
  double align_dir_ = kNaN;       // [ours] rad, world: the way along its axis the rail is aligned to
  double align_end_ = 0.0;        // [ours] the end pushed while turning: +1 front, -1 rear, 0 none yet
  RotationResponse rail_turn_;    // [ours] rail_align_turn: the turn per metre against the push's angle to the motion
};

}  // namespace cp::control
