#include <gtest/gtest.h>

#include "control/controller_factory.hpp"
#include "control/params.hpp"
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
  EXPECT_NE(errorOf("{response_max_offset: 1.6}").find("controller.response_max_offset"), std::string::npos);
  EXPECT_NE(errorOf("{response_memory: 0.5}").find("controller.response_memory"), std::string::npos);
  EXPECT_NE(errorOf("{response_prior_weight: -1}").find("controller.response_prior_weight"), std::string::npos);
  EXPECT_NE(errorOf("{response_turn_distance: 11}").find("controller.response_turn_distance"), std::string::npos);
  EXPECT_NE(errorOf("{response_turn_ratio: 1.1}").find("controller.response_turn_ratio"), std::string::npos);
  EXPECT_NE(errorOf("{response_turn_max: -0.1}").find("controller.response_turn_max"), std::string::npos);
  EXPECT_NE(errorOf("{response_rotation_prior: 101}").find("controller.response_rotation_prior"), std::string::npos);
  EXPECT_EQ(errorOf("{response_max_offset: 1.5, response_memory: 1, response_prior_weight: 0, response_turn_distance: 10, "
                    "response_turn_ratio: 1, response_turn_max: 1.5, response_rotation_prior: -100}"),
            "");
}

TEST(SkillParams, OursKeepsTheScenesKeysAndImprovesTheRest) {
  const SkillParams p = loadSkillParams(reader("{corridor_guard: 0.2, forget_prior: true}"));
  EXPECT_EQ(p.explicit_keys.size(), 2u);
  const SkillParams ours = withImprovements(p);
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
