#pragma once
// control's check world: a small Box2D top-view pushing world, used by
// control's closed-loop tests and the task-level table tool in bench/control
// (never by the product, whose simulator is sim/). Deliberately simpler than
// sim/ and independent of it, so that a choice of the skill measured in both
// worlds is not an artefact of one physics model: a kinematic disc robot with
// an acceleration limit pushes one dynamic object held back by floor friction
// (one friction joint to the ground, optionally off-centre, which makes the
// object drift to one side), observed with Gaussian position noise.
#include <cmath>
#include <string>
#include <vector>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"

namespace cp::checkworld {

struct ObjectSpec {
  std::string name;
  bool box = false;          ///< box (half extents hx, hy) or disc (radius)
  double radius = 0.10;      ///< disc radius
  double hx = 0.1, hy = 0.1; ///< box half extents
  double mass = 1.0;         ///< kg
  double friction = 0.4;     ///< floor friction coefficient
  double com_offset_y = 0.0; ///< centre of mass offset (object frame), m
  double friction_offset_y = 0.0;  ///< where floor friction acts (object frame), m: drift
  double boundingRadius() const { return box ? std::hypot(hx, hy) : radius; }
};

/// The object set of the closed-loop runs (shapes, masses, frictions, offsets).
std::vector<ObjectSpec> standardObjects();

struct TrialSpec {
  std::vector<Vec2> path;      ///< waypoints (resampled by the runner)
  double width = 1.6;
  ObjectSpec object;
  unsigned seed = 1;
  double robot_radius = 0.23;
  double noise = 0.005;        ///< m, std-dev of observed positions
  double dt = 0.05;            ///< control period
  double max_time = 300.0;
  double max_accel = 1.0;      ///< m/s^2 of the robot base
  double goal_tolerance = 0.1; ///< m: delivered = the controller says done and the true error is within this
};

struct TrialResult {
  bool delivered = false;
  bool violated = false;
  double time = 0.0;
  double final_error = 0.0;
  double max_violation = -1.0;  ///< largest excursion past the corridor edge (m)
  double max_robot_violation = -1.0, max_object_violation = -1.0;
  double violation_time = 0.0;  ///< when the largest excursion happened
  std::string end_state, reason;
  double mean_abs_gamma = 0.0;
  double final_mu_gamma = 0.0;
};

/// Runs one push from the path's start to its end with the given controller.
TrialResult runTrial(control::PushController& controller, const TrialSpec& spec);

std::vector<Vec2> straightPath(double length = 3.14);
std::vector<Vec2> sinePath(double x_end = 2.0 * 3.14159265358979);

}  // namespace cp::checkworld
