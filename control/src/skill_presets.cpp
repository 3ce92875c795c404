#include "control/skill_presets.hpp"

#include <map>
#include <stdexcept>

#include "control/skill_param_table.hpp"

namespace cp::control {

namespace {

// Why each `ours` value: control/README.md, "Improvements in `ours`"
// (measured in both Box2D worlds: control's check world and sim/ through
// `corridor_push eval`).
const std::map<std::string, std::vector<PresetEntry>>& presets() {
  static const std::map<std::string, std::vector<PresetEntry>> table = {
      {"ours",
       {
           {"target_margin", "0.15"},        // Eq. 2 keeps 15 cm in reserve: the object stays nearer the path
           {"corridor_guard", "0.12"},       // the robot's disc stays inside the corridor
           {"relocate_clearance", "0.10"},   // orbit clear of the object while relocating
           {"compensation", "false"},        // Eq. 6 and Eq. 7 off: they cost deliveries and time
           {"speed_modulation", "false"},
           {"forget_prior", "false"},        // sigma_alpha stays wide enough for curves
           {"approach_behind", "true"},      // reach the pushing pose without dragging the object
           {"goal_slowdown_distance", "0.15"},  // do not overshoot (0.3: the last 0.3 m took 5-9 s)
           {"goal_slowdown_min_speed", "0.06"},  // but do not creep to it either
           {"done_margin", "0.03"},          // stop inside the tolerance, not on its noisy edge
           {"fit_fallback_range", "1.0"},    // near the goal, a fallback target the robot can push from inside
           {"push_align_gain", "2.0"},       // slide back onto the push line while pushing
           {"push_align_max_slip", "0.5"},   // but not round an object that goes its own way
           {"response_rail_gate", "true"},   // a rail as the learned response model judges it
           {"stall_fit_time", "6"},          // stuck at the edge 6 s: a target whose pushing pose fits the corridor
           {"corridor_guard_room", "0"},     // where it cannot pass the object, the robot stays inside (w = 1.0)
           {"stall_room_time", "10"},        // unless stuck 10 s: then its room past the edge until it moves on
           {"corridor_guard_min_angle", "0.35"},  // and in a corridor where it cannot push 20 deg off behind from inside
           {"push_align_narrow_gain", "2.0"},  // and where the robot cannot pass the object (w = 1.0)
           {"target_min_d_max", "0.05"},     // the margin never leaves Eq. 2 infeasible (small objects)
           {"target_object_reserve", "0.05"},  // and the push line keeps a large object's own disc inside (w = 1.0)
           {"push_steer_gain", "0.3"},       // an object that keeps its own direction is pushed across it
           {"push_steer_max", "0.35"},
           {"push_steer_alpha", "0.2"},
           {"push_yaw_steer_gain", "1.0"},   // turn against gamma: the bumper drags the object back
           {"push_yaw_steer_max", "0.5"},
           {"heading_gain", "5.0"},          // face the object quickly: a turning bumper drags what it touches
           {"done_stall_time", "3"},         // stuck inside the tolerance at the round end: done, not round it past the edge
       }},
      {"no_compensation", {{"compensation", "false"}, {"speed_modulation", "false"}}},
      {"no_adaptation", {{"adaptation", "false"}}},
      {"zeta1", {{"zeta_override", "1"}}},
  };
  return table;
}

void set(SkillParams& p, const SkillParamDecl& d, const std::string& value) {
  switch (d.kind) {
    case SkillParamDecl::Kind::Number: p.*d.number = std::stod(value); return;
    case SkillParamDecl::Kind::Flag:
      if (value != "true" && value != "false") break;
      p.*d.flag = value == "true";
      return;
    case SkillParamDecl::Kind::Text: p.*d.text = value; return;
  }
  throw std::logic_error(std::string("preset value '") + value + "' of " + d.key + " is not a flag");
}

}  // namespace

const std::vector<PresetEntry>& presetOf(const std::string& controller) {
  static const std::vector<PresetEntry> none;
  const auto it = presets().find(controller);
  return it == presets().end() ? none : it->second;
}

SkillParams applyPreset(const std::string& controller, SkillParams p) {
  for (const PresetEntry& e : presetOf(controller)) {
    const SkillParamDecl* d = findSkillParam(e.key);
    if (!d) throw std::logic_error(std::string("preset of ") + controller + " names an undeclared key " + e.key);
    if (!p.isExplicit(e.key)) set(p, *d, e.value);
  }
  return p;
}

}  // namespace cp::control
