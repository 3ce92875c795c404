#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "control/controller_factory.hpp"
#include "control/params.hpp"
#include "control/skill_param_table.hpp"
#include "control/skill_presets.hpp"
#include "core/errors.hpp"

using namespace cp::control;

namespace {
cp::YamlReader reader(const std::string& yaml) {
  return cp::YamlReader(YAML::Load(yaml), "scene.yaml", "controller");
}
std::string errorOf(const std::string& yaml) {
  try {
    loadSkillParams(reader(yaml));
  } catch (const cp::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SkillParams, DefaultsAreThePapersValues) {
  const SkillParams p;
  EXPECT_DOUBLE_EQ(p.v_max, 0.15);
  EXPECT_DOUBLE_EQ(p.mu_alpha0, cp::kPi);
  EXPECT_DOUBLE_EQ(p.sigma_alpha0, cp::kPi / 3.0);
  EXPECT_DOUBLE_EQ(p.goal_tolerance, 0.1);
  EXPECT_TRUE(p.compensation && p.adaptation && p.speed_modulation);
  EXPECT_FALSE(p.approach_behind || p.orbit_flip || p.least_violation_fallback);
  EXPECT_EQ(p.corridor_guard, 0.0);
  EXPECT_EQ(p.zeta_override, 0.0);
}

TEST(SkillParams, EmptyMappingGivesDefaults) {
  const SkillParams p = loadSkillParams(reader("{}"));
  EXPECT_DOUBLE_EQ(p.v_max, 0.15);
  EXPECT_EQ(p.type, "paper");
}

TEST(SkillParams, ReadsKeys) {
  const SkillParams p = loadSkillParams(reader("{v_max: 0.2, sigma_alpha0: 0.5, compensation: false, timeout: 60}"));
  EXPECT_DOUBLE_EQ(p.v_max, 0.2);
  EXPECT_DOUBLE_EQ(p.sigma_alpha0, 0.5);
  EXPECT_FALSE(p.compensation);
  EXPECT_DOUBLE_EQ(p.timeout, 60.0);
}

TEST(SkillParams, UnknownKeyIsAnInputErrorNamingIt) {
  const std::string e = errorOf("{v_maxx: 0.2}");
  EXPECT_NE(e.find("scene.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.v_maxx"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'v_max'?"), std::string::npos) << e;
  // Far from every key: no guess, but where the keys are listed.
  const std::string far = errorOf("{completely_different: 1}");
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("control/README.md"), std::string::npos) << far;
}

TEST(SkillParams, WrongTypeAndOutOfRangeNameTheKey) {
  EXPECT_NE(errorOf("{v_max: fast}").find("controller.v_max"), std::string::npos);
  const std::string e = errorOf("{v_max: -1}");
  EXPECT_NE(e.find("scene.yaml: controller.v_max"), std::string::npos) << e;
  EXPECT_NE(errorOf("{sigma_alpha_min: 2, sigma_alpha_max: 1}").find("sigma_alpha_min"), std::string::npos);
  EXPECT_NE(errorOf("{type: magic}").find("controller.type"), std::string::npos);
  // [ours] declared ranges
  EXPECT_NE(errorOf("{fit_max_miss: 0.5}").find("controller.fit_max_miss"), std::string::npos);
  EXPECT_NE(errorOf("{push_align_gain: 11}").find("controller.push_align_gain"), std::string::npos);
  EXPECT_NE(errorOf("{push_steer_gain: 3}").find("controller.push_steer_gain"), std::string::npos);
  EXPECT_NE(errorOf("{push_steer_max: 2}").find("controller.push_steer_max"), std::string::npos);
  EXPECT_NE(errorOf("{push_steer_alpha: -0.1}").find("controller.push_steer_alpha"), std::string::npos);
  EXPECT_NE(errorOf("{push_align_max_slip: 3.2}").find("controller.push_align_max_slip"), std::string::npos);
  EXPECT_EQ(errorOf("{push_align_max_slip: 0.5}"), "");
  EXPECT_NE(errorOf("{push_yaw_steer_gain: 6}").find("controller.push_yaw_steer_gain"), std::string::npos);
  EXPECT_NE(errorOf("{push_yaw_steer_max: -1}").find("controller.push_yaw_steer_max"), std::string::npos);
  EXPECT_NE(errorOf("{push_yaw_window: 3.2}").find("controller.push_yaw_window"), std::string::npos);
  EXPECT_EQ(errorOf("{push_yaw_steer_gain: 1, push_yaw_steer_max: 0.5, push_yaw_window: 0.4}"), "");
  EXPECT_NE(errorOf("{target_min_d_max: 0.6}").find("controller.target_min_d_max"), std::string::npos);
  EXPECT_NE(errorOf("{push_align_narrow_gain: -1}").find("controller.push_align_narrow_gain"), std::string::npos);
  EXPECT_EQ(errorOf("{fit_max_miss: 0.1, push_steer_gain: 0.3, push_steer_max: 0.35, push_steer_alpha: 0.4}"), "");
  EXPECT_EQ(errorOf("{target_min_d_max: 0.5, push_align_narrow_gain: 10}"), "");
  EXPECT_NE(errorOf("{response_memory: 0.5}").find("controller.response_memory"), std::string::npos);
  EXPECT_NE(errorOf("{response_prior_weight: -1}").find("controller.response_prior_weight"), std::string::npos);
  EXPECT_NE(errorOf("{response_turn_ratio: 1.1}").find("controller.response_turn_ratio"), std::string::npos);
  EXPECT_EQ(errorOf("{response_memory: 1, response_prior_weight: 0, response_turn_ratio: 1, response_rail_gate: true}"),
            "");
}

// The rail and response experiments left off in every preset were removed
// (control/README.md, "Improvements in `ours`"): a scene naming one of their keys is
// refused as any unknown key, naming it.
TEST(SkillParams, RemovedExperimentKeysAreUnknown) {
  for (const char* key :
       {"response_max_offset", "response_turn_distance", "response_turn_max", "response_rotation_prior",
        "response_bearing_push", "response_bearing_width", "response_bearing_max", "response_bearing_lookahead",
        "response_bearing_future_weight", "response_bearing_explore", "response_bearing_switch", "rail_steer_gain",
        "rail_steer_max", "rail_drive_lookahead", "rail_drive_max_shift", "rail_drive_engage",
        "rail_drive_turn_prior", "rail_hold_steer", "rail_align_turn", "rail_align_gain", "rail_align_max",
        "rail_align_lever", "rail_align_min_slope"}) {
    EXPECT_EQ(findSkillParam(key), nullptr) << key;
    const std::string e = errorOf(std::string("{") + key + ": 0}");
    EXPECT_NE(e.find(std::string("controller.") + key), std::string::npos) << e;
    EXPECT_NE(e.find("unknown controller parameter"), std::string::npos) << e;
  }
}

TEST(SkillParams, OursKeepsTheScenesKeysAndImprovesTheRest) {
  const SkillParams p = loadSkillParams(reader("{corridor_guard: 0.2, forget_prior: true}"));
  EXPECT_EQ(p.explicit_keys.size(), 2u);
  const SkillParams ours = applyPreset("ours", p);
  EXPECT_DOUBLE_EQ(ours.corridor_guard, 0.2);
  EXPECT_TRUE(ours.forget_prior);
  EXPECT_TRUE(ours.approach_behind);
  EXPECT_GT(ours.target_margin, 0.0);
  EXPECT_GT(ours.push_align_gain, 0.0);
  EXPECT_GT(ours.push_steer_gain, 0.0);
  EXPECT_GT(ours.push_align_narrow_gain, 0.0);
  EXPECT_GT(ours.target_min_d_max, 0.0);
  // The other controllers run the scene's values as they are.
  EXPECT_FALSE(p.approach_behind);
  EXPECT_EQ(p.target_margin, 0.0);
  EXPECT_EQ(p.push_align_narrow_gain, 0.0);
  EXPECT_EQ(p.target_min_d_max, 0.0);
}

TEST(SkillParams, OursPresetGivesTheMeasuredValues) {
  // The values Table I was measured with (control/README.md, "Improvements in `ours`").
  const SkillParams ours = applyPreset("ours", SkillParams{});
  EXPECT_DOUBLE_EQ(ours.target_margin, 0.15);
  EXPECT_DOUBLE_EQ(ours.corridor_guard, 0.12);
  EXPECT_DOUBLE_EQ(ours.heading_gain, 5.0);
  EXPECT_DOUBLE_EQ(ours.goal_slowdown_min_speed, 0.06);
  EXPECT_FALSE(ours.compensation || ours.speed_modulation || ours.forget_prior);
  EXPECT_TRUE(ours.approach_behind && ours.response_rail_gate);
  EXPECT_NO_THROW(validate(ours));
  // The other named controllers: the defaults but for their own keys.
  EXPECT_FALSE(applyPreset("no_adaptation", SkillParams{}).adaptation);
  EXPECT_DOUBLE_EQ(applyPreset("zeta1", SkillParams{}).zeta_override, 1.0);
  EXPECT_FALSE(applyPreset("no_compensation", SkillParams{}).compensation);
  EXPECT_TRUE(presetOf("paper").empty());
  EXPECT_TRUE(presetOf("authors").empty());
}

TEST(SkillParams, EveryPresetNamesDeclaredKeysWithValuesInRange) {
  for (const std::string& name : controllerNames()) {
    SkillParams p = applyPreset(name, SkillParams{});
    EXPECT_NO_THROW(validate(p)) << name;
    for (const PresetEntry& e : presetOf(name)) EXPECT_NE(findSkillParam(e.key), nullptr) << name << ": " << e.key;
  }
}

TEST(SkillParams, MakeControllerRefusesWhatThePresetMakesInconsistent) {
  // goal_tolerance 0.02 is valid alone, but ours' done_margin 0.03 must stay below it.
  const SkillParams p = loadSkillParams(reader("{goal_tolerance: 0.02}"));
  EXPECT_NO_THROW(makeController("paper", p));
  EXPECT_THROW(makeController("ours", p), cp::InputError);
}

TEST(SkillParams, DefaultsComeFromTheDeclarations) {
  const SkillParams p;
  for (const SkillParamDecl& d : skillParamDecls()) {
    switch (d.kind) {
      case SkillParamDecl::Kind::Number: EXPECT_EQ(p.*d.number, d.default_number) << d.key; break;
      case SkillParamDecl::Kind::Flag: EXPECT_EQ(p.*d.flag, d.default_flag) << d.key; break;
      case SkillParamDecl::Kind::Text: EXPECT_EQ(p.*d.text, d.default_text) << d.key; break;
    }
  }
  EXPECT_NO_THROW(validate(p));
}

TEST(SkillParams, EveryDeclaredRangeIsEnforcedAtItsBounds) {
  // Just outside each declared bound is refused naming the key; the bounds themselves are read.
  for (const SkillParamDecl& d : skillParamDecls()) {
    if (d.kind != SkillParamDecl::Kind::Number) continue;
    const double below = d.lo_open ? d.lo : d.lo - 1e-9 * std::max(1.0, std::abs(d.lo));
    const double over = d.hi + 1e-9 * std::max(1.0, std::abs(d.hi));
    for (double bad : {below, over}) {
      std::ostringstream yaml;
      yaml.precision(17);
      yaml << "{" << d.key << ": " << bad << "}";
      EXPECT_NE(errorOf(yaml.str()).find(std::string("controller.") + d.key), std::string::npos) << yaml.str();
    }
  }
}
