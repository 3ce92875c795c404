#pragma once
// `authors`: the behaviour of the authors' published ROS implementation
// (squirrel_manipulation's DynamicPush.cpp on PushPlanner.cpp), not the
// paper's text. Each departure is an authors_* parameter (params.hpp) and a
// small function of authors_law.hpp / authors_target.hpp; file and commit of
// each in control/README.md. The stop rules (delivered, timeout, no progress,
// object lost) are the same as every other controller's, so the harness
// judges them alike.
#include <string>

#include "control/authors_law.hpp"
#include "control/authors_target.hpp"
#include "control/params.hpp"
#include "control/push_controller.hpp"
#include "control/skill_watchdog.hpp"

namespace cp::control {

class AuthorsPushController : public PushController {
 public:
  explicit AuthorsPushController(const SkillParams& p, std::string name = "authors");
  void reset(const Corridor& corridor, const Vec2& goal) override;
  SkillOutput step(const SkillInput& in) override;
  std::string name() const override { return name_; }

 private:
  SkillOutput stopped(SkillOutput out, const std::string& reason) const;
  /// Stops the tick on the watchdog's verdict (Done and Fail end the push).
  SkillOutput halt(SkillOutput out, const WatchVerdict& v);
  void learn(const Vec2& object, double alpha);

  std::string name_;
  SkillParams p_;
  bool ready_ = false;
  Corridor corridor_;
  Vec2 goal_ = Vec2::Zero();
  AuthorsTargetSelector selector_;
  AuthorsAlphaStats alpha_stats_;
  AuthorsGammaMean gamma_mean_;
  AuthorsHeading heading_;

  PushState state_ = PushState::Approach;
  std::string reason_;
  SkillWatchdog watchdog_;
  double t_prev_ = kNaN;  // the last tick's time, for the heading loop's dt

  // gamma between ticks: the object where it last moved, the previous tick's target and alpha.
  bool have_prev_ = false;
  Vec2 prev_object_ = Vec2::Zero(), prev_target_ = Vec2::Zero();
  double prev_alpha_ = kPi;
  double gamma_ = 0.0, gamma_old_ = 0.0;
  bool have_gamma_ = false;
};

}  // namespace cp::control
