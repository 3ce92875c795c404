#pragma once
// The skill's parameters that a scene decides when its `controller:`
// mapping does not: which controller, where it stops, how fast it goes and
// how far it may turn off the object with a camera on the robot. One
// function for every mode (loadScene for run, sim, replay, demo; eval for
// its trials), so a push and an eval trial of the same scene run the same skill.
#include "control/params.hpp"
#include "core/camera_info.hpp"

namespace cp::pipeline {

/// The skill stops at this fraction of the judge's goal tolerance, so that
/// sensing noise and latency do not turn its "done" into a near miss. Used
/// by the scene defaults and by the evaluation alike.
constexpr double kSkillStopFraction = 0.6;

/// Sets every member the scene's `controller:` mapping left out
/// (skill.explicit_keys): `type` to the product's controller (ours),
/// `goal_tolerance` to kSkillStopFraction of the judge's `judge_tolerance`
/// and `v_max` to the robot's `max_speed`. A member the mapping set keeps its value.
void applySceneSkillDefaults(control::SkillParams& skill, double judge_tolerance, double max_speed);

/// With a camera on the robot: `push_yaw_window`, unless the mapping set
/// it, to onboardYawWindow of the camera's intrinsics.
void applyOnboardSkillDefault(control::SkillParams& skill, const CameraIntrinsics& onboard);

/// How far (rad) the heading may turn off the bearing to the object while
/// the robot steers a push by turning (control's push_yaw_window) when the
/// camera on the robot must keep the object in view: half of its half
/// horizontal field of view, so the object's face, which spans a good part
/// of the view at pushing distance, stays in the image.
double onboardYawWindow(const CameraIntrinsics& intrinsics);

}  // namespace cp::pipeline
