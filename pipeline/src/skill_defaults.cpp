#include "pipeline/skill_defaults.hpp"

#include <cmath>

namespace cp::pipeline {

void applySceneSkillDefaults(control::SkillParams& skill, double judge_tolerance, double max_speed) {
  // The product's controller is `ours` (control/README.md) unless the scene names another.
  if (!skill.isExplicit("type")) skill.type = control::kSceneController;
  if (!skill.isExplicit("goal_tolerance")) skill.goal_tolerance = kSkillStopFraction * judge_tolerance;
  if (!skill.isExplicit("v_max")) skill.v_max = max_speed;
}

void applyOnboardSkillDefault(control::SkillParams& skill, const CameraIntrinsics& onboard) {
  if (!skill.isExplicit("push_yaw_window")) skill.push_yaw_window = onboardYawWindow(onboard);
}

double onboardYawWindow(const CameraIntrinsics& intrinsics) {
  return 0.5 * std::atan2(0.5 * intrinsics.width, intrinsics.fx());
}

}  // namespace cp::pipeline
