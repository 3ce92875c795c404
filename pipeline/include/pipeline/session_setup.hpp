#pragma once
// The one path from a loaded scene to what a push needs, for every mode:
// `run`, `sim` / `demo`, `replay`, eval's trials and the benchmarks all call
// sessionSetup(), so a scene key (a timeout, the collision monitor, the
// safety limits, a camera's latency) reaches each of them the same way. A
// mode states only what it decides itself (SessionOverrides): the goal of
// --goal, eval's protocol corridor built for the true object radius, its
// own time limit, how long it waits for a first fix.
#include <optional>

#include "control/params.hpp"
#include "core/geometry.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

/// When the frames of the scene's first overhead camera and of its onboard
/// camera arrive (each camera's `latency`, the overhead one's simulated rate
/// `sim.fps`, sim.onboard_fps); a mount the scene has no camera for
/// delivers at once, every tick. (`sim` times every fixed camera of the
/// list itself: SimStateSource::applySceneCameras.)
struct CameraTiming {
  double overhead_latency = 0.0;  ///< s from exposure to arrival
  double overhead_fps = 0.0;      ///< Hz the simulated overhead camera renders at; 0: every tick
  double onboard_latency = 0.0;   ///< s, the camera on the robot
  double onboard_fps = 10.0;      ///< Hz of the camera on the robot (sim.onboard_fps)
};

/// What a mode decides instead of its scene; an unset member keeps the scene's value.
struct SessionOverrides {
  std::optional<Vec2> goal;             ///< else the scene's `goal:` (InputError without one)
  std::optional<double> object_radius;  ///< m; else the scene's object.radius (nullopt there: perceived)
  std::optional<double> time_limit;     ///< s; else SessionParams' 300
  std::optional<double> wait_timeout;   ///< s to see robot and object; else SessionParams' 10
  std::optional<double> settle_time;    ///< s the world runs stopped before the judge looks; else 2
  std::optional<bool> log_states;       ///< the operator's state log; else on
};

/// Everything a push takes from its scene.
struct SessionSetup {
  /// Goal, radii, the judge's tolerance, the timeouts, the collision monitor
  /// (its deceleration is robot.safety.max_linear_accel: the monitor brakes
  /// no harder than the safety layer lets the base).
  SessionParams session;
  /// The scene's `controller:` with the scene defaults (applySceneSkillDefaults
  /// for the scene's goal_tolerance and max_speed; loadScene's onboard window).
  control::SkillParams skill;
  /// robot.safety (max_speed from robot.max_speed); its state_timeout is the
  /// session's stale_timeout.
  robot_io::SafetyParams safety;
  CameraTiming cameras;
};

/// The scene's camera timing (see CameraTiming).
CameraTiming cameraTiming(const Scene& scene);

/// The push's setup from `scene` (loaded by loadScene, perhaps patched by the
/// mode: eval's `eval:` mapping, sim's --goal) and the mode's overrides.
/// InputError naming the scene file when there is no goal at all.
SessionSetup sessionSetup(const Scene& scene, const SessionOverrides& overrides = {});

}  // namespace cp::pipeline
