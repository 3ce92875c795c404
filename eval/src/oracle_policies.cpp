#include "eval/oracle_policies.hpp"

#include <algorithm>
#include <cmath>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"
#include "eval/oracle_controller.hpp"

namespace cp::eval {

namespace {

constexpr double kSlowShare = 0.6;    // ours-slow's share of V_max
constexpr double kShiftRadii = 0.35;  // ours-left/right: the told centre's offset, in object radii
constexpr double kInsideStallTime = 10.0;  // s stuck before ours-inside takes room past the edge

/// A controller told the object is `share` bounding radii to the left
/// (negative: right) of where it is, across the line from the robot to it:
/// it then pushes that far off the centre and the object turns as it goes.
class ShiftedObject : public control::PushController {
 public:
  ShiftedObject(std::unique_ptr<control::PushController> inner, double shift_m)
      : inner_(std::move(inner)), shift_m_(shift_m) {}
  void reset(const Corridor& corridor, const Vec2& goal) override { inner_->reset(corridor, goal); }
  control::SkillOutput step(const control::SkillInput& in) override {
    control::SkillInput told = in;
    const Vec2 d = in.object - in.robot.position();
    const double n = d.norm();
    if (in.object_visible && std::isfinite(n) && n > 1e-6) told.object += shift_m_ * Vec2(-d.y() / n, d.x() / n);
    return inner_->step(told);
  }
  std::string name() const override { return inner_->name(); }

 private:
  std::unique_ptr<control::PushController> inner_;
  double shift_m_;
};

/// `first` until it gives up (state Failed), then `second` from there on.
class Fallback : public control::PushController {
 public:
  Fallback(std::unique_ptr<control::PushController> first, std::unique_ptr<control::PushController> second)
      : first_(std::move(first)), second_(std::move(second)) {}
  void reset(const Corridor& corridor, const Vec2& goal) override {
    corridor_ = corridor;
    goal_ = goal;
    switched_ = false;
    first_->reset(corridor, goal);
  }
  control::SkillOutput step(const control::SkillInput& in) override {
    if (!switched_) {
      control::SkillOutput out = first_->step(in);
      if (out.state != control::PushState::Failed) return out;
      switched_ = true;
      second_->reset(corridor_, goal_);
    }
    return second_->step(in);
  }
  std::string name() const override { return first_->name() + ">" + second_->name(); }

 private:
  std::unique_ptr<control::PushController> first_, second_;
  Corridor corridor_;
  Vec2 goal_ = Vec2::Zero();
  bool switched_ = false;
};

/// `p` with `key` set by the oracle (the preset then leaves it).
void setExplicit(control::SkillParams& p, const std::string& key) {
  if (!p.isExplicit(key)) p.explicit_keys.push_back(key);
}

std::unique_ptr<control::PushController> single(const std::string& name, const control::SkillParams& skill,
                                                const sim::World& truth, const sim::ObjectSpec& object,
                                                double judge_tolerance) {
  if (name == "ours" || name == "ours-sensed") return control::makeController("ours", skill);
  if (name == "ours-inside") {
    control::SkillParams p = skill;
    p.corridor_guard_room = 0.0;
    p.stall_room_time = kInsideStallTime;
    setExplicit(p, "corridor_guard_room");
    setExplicit(p, "stall_room_time");
    return control::makeController("ours", p);
  }
  if (name == "ours-slow") {
    control::SkillParams p = skill;
    p.v_max = std::max(p.v_min, kSlowShare * p.v_max);
    setExplicit(p, "v_max");
    return control::makeController("ours", p);
  }
  if (name == "ours-left" || name == "ours-right") {
    const double shift = (name == "ours-left" ? 1.0 : -1.0) * kShiftRadii * object.bounding_radius;
    return std::make_unique<ShiftedObject>(control::makeController("ours", skill), shift);
  }
  if (name == "dipole" || name == "paper") return control::makeController(name, skill);
  if (name == "mpc") {
    OracleParams params;
    params.done_tolerance = 0.9 * judge_tolerance;
    return std::make_unique<OracleController>(truth, object, skill, params);
  }
  throw InputError("oracle: unknown policy '" + name + "'");
}

}  // namespace

const std::vector<OraclePolicy>& oraclePolicies() {
  static const std::vector<OraclePolicy> list = {
      {"ours-sensed", false}, {"ours", true},        {"ours-inside", true}, {"ours-slow", true},
      {"ours-left", true},    {"ours-right", true},  {"dipole", true},      {"mpc", true},
      {"ours-inside>mpc", true},
  };
  return list;
}

bool isOraclePolicy(const std::string& controller) { return controller.rfind(kOraclePolicyPrefix, 0) == 0; }

std::unique_ptr<control::PushController> makeOraclePolicy(const std::string& name, const control::SkillParams& skill,
                                                           const sim::World& truth, const sim::ObjectSpec& object,
                                                           double judge_tolerance) {
  const auto chain = name.find('>');
  if (chain == std::string::npos) return single(name, skill, truth, object, judge_tolerance);
  return std::make_unique<Fallback>(makeOraclePolicy(name.substr(0, chain), skill, truth, object, judge_tolerance),
                                    makeOraclePolicy(name.substr(chain + 1), skill, truth, object, judge_tolerance));
}

}  // namespace cp::eval
