#include "sim/sim_config.hpp"

#include <string>

#include "core/errors.hpp"

namespace cp::sim {

namespace {

template <typename T, typename Validate>
T checked(const YamlReader& r, T p, Validate validate) {
  try {
    validate(p);
  } catch (const InputError& e) {
    throw InputError(r.file() + ": " + e.what());
  }
  return p;
}

// Each range is far beyond any Robotino (kg, m/s, m/s^2, N, s ...): it keeps
// a typo such as 1e308 out of the physics; validate() then checks what
// depends on more than one key.
std::vector<ParamDecl<WorldParams>> declareWorld() {
  using P = WorldParams;
  return {
      {"robot_radius", &P::robot_radius, 0.05, 1.0, "m", "the robot's disc (Robotino: 0.23 m)"},
      {"robot_mass", &P::robot_mass, 0.1, 1000.0, "kg", "the robot's mass (Robotino: about 20 kg)"},
      {"max_linear_accel", &P::max_linear_accel, 0.01, 100.0, "m/s^2", "ramp limit of the drive's velocity setpoint"},
      {"max_angular_accel", &P::max_angular_accel, 0.01, 100.0, "rad/s^2", "ramp limit of the drive's yaw-rate setpoint"},
      {"max_speed", &P::max_speed, 0.01, 10.0, "m/s", "commands beyond are clamped (the hardware's limit)"},
      {"max_angular_speed", &P::max_angular_speed, 0.01, 20.0, "rad/s", "yaw-rate commands beyond are clamped"},
      {"max_drive_force", &P::max_drive_force, 0.1, 1e5, "N", "most traction the wheels give (a heavy object stops the robot)"},
      {"max_drive_torque", &P::max_drive_torque, 0.01, 1e4, "N m", "likewise for turning"},
      {"drive_integral_time", &P::drive_integral_time, 1e-4, 10.0, "s", "integral time of the velocity loop (no steady speed loss under load)"},
      {"floor_friction_scale", &P::floor_friction_scale, 0.01, 100.0, "", "multiplies every object's floor friction (0.7 ~ tiles, 1.3 ~ carpet)"},
      {"gravity", &P::gravity, 0.1, 100.0, "m/s^2", "for the normal loads of floor friction"},
      {"obstacle_friction", &P::obstacle_friction, 0.0, 10.0, "", "Coulomb coefficient of robot and object against walls"},
      {"map_border_walls", &P::map_border_walls, 0, 1, "", "the map's edge is a wall (nothing leaves the map)"},
      {"max_support_points", &P::max_support_points, 3, 10000, "", "cap on friction points per object (cost per substep)"},
      {"physics_dt", &P::physics_dt, 1e-5, 0.05, "s", "fixed physics substep"},
      {"velocity_iterations", &P::velocity_iterations, 1, 1000, "", "Box2D velocity solver iterations"},
      {"position_iterations", &P::position_iterations, 1, 1000, "", "Box2D position solver iterations"},
      {"odometry_scale_sigma", &P::odometry_scale_sigma, 0.0, 1.0, "", "per-run scale error of the measured wheel speeds, 1-sigma (0.01: 1 %)"},
      {"odometry_yaw_bias_sigma", &P::odometry_yaw_bias_sigma, 0.0, 1.0, "rad/s", "per-run yaw-rate bias of the odometry, 1-sigma"},
      {"odometry_starts_at_zero", &P::odometry_starts_at_zero, 0, 1, "", "odometry starts at [0, 0, 0] like a booted Robotino (false: at the start pose)"},
      {"distance_sensor_range", &P::distance_sensor_range, 0.01, 10.0, "m", "the infrared sensors see this far from the rim (Robotino: about 0.30 m)"},
      {"distance_sensor_noise", &P::distance_sensor_noise, 0.0, 1.0, "m", "white noise on a reading that sees something, 1-sigma"},
      {"person_yield_margin", &P::person_yield_margin, 0.0, 5.0, "m", "a person keeps this far from a robot or object at rest"},
      {"rest_speed", &P::rest_speed, 1e-4, 1.0, "m/s", "below it (rim speed) the robot and the object count as at rest"},
      {"person_patience", &P::person_patience, 0.0, 86400.0, "s", "a person waits this long for one at rest in its way, then walks around"},
  };
}

std::vector<ParamDecl<NoiseParams>> declareNoise() {
  using P = NoiseParams;
  return {
      {"position_sigma", &P::position_sigma, 0.0, 1.0, "m", "white noise on the robot's and the object's positions, per axis"},
      {"yaw_sigma", &P::yaw_sigma, 0.0, 3.2, "rad", "white noise on their yaw"},
      {"radius_sigma", &P::radius_sigma, 0.0, 1.0, "m", "per-run bias of the object's radius estimate"},
      {"latency", &P::latency, 0.0, 1.0, "s", "age of the state reported (camera and processing)"},
      {"dropout_prob", &P::dropout_prob, 0.0, 1.0, "", "chance per tick that a target is not seen"},
      {"dropout_persistence", &P::dropout_persistence, 0.0, 1.0, "", "chance a dropout goes on the next tick (0.8: bursts of about 5 ticks)"},
  };
}

std::vector<ParamDecl<RenderParams>> declareRender() {
  using P = RenderParams;
  return {
      {"noise_sigma", &P::noise_sigma, 0.0, 255.0, "grey", "white Gaussian pixel noise (0: none)"},
      {"blur_sigma", &P::blur_sigma, 0.0, 50.0, "px", "Gaussian blur of the optics (0: none)"},
      {"seed", &P::seed, 0, 18446744073709551615.0, "", "noise seed (frame k of a renderer uses seed and k)"},
      {"supersampling", &P::supersampling, 1, 8, "", "samples per pixel side at tags and edges"},
      {"floor_bgr", &P::floor_bgr, 0, 255, "", "the floor's colour (blue, green, red)"},
      {"obstacle_bgr", &P::obstacle_bgr, 0, 255, "", "the obstacles' colour (blue, green, red)"},
      {"robot_bgr", &P::robot_bgr, 0, 255, "", "the robot's colour (blue, green, red)"},
      {"tag_black", &P::tag_black, 0.0, 255.0, "grey", "the tags' black cells"},
      {"tag_white", &P::tag_white, 0.0, 255.0, "grey", "the tags' white cells"},
      {"floor_tile", &P::floor_tile, 0.0, 100.0, "m", "floor tile size of a faint checker (0: plain floor)"},
  };
}

}  // namespace

const std::vector<ParamDecl<WorldParams>>& worldParamDecls() {
  static const std::vector<ParamDecl<WorldParams>> decls = declareWorld();
  return decls;
}
const std::vector<ParamDecl<NoiseParams>>& noiseParamDecls() {
  static const std::vector<ParamDecl<NoiseParams>> decls = declareNoise();
  return decls;
}
const std::vector<ParamDecl<RenderParams>>& renderParamDecls() {
  static const std::vector<ParamDecl<RenderParams>> decls = declareRender();
  return decls;
}

std::string worldParamsMarkdownTable() { return declaredMarkdownTable(worldParamDecls()); }
std::string noiseParamsMarkdownTable() { return declaredMarkdownTable(noiseParamDecls()); }
std::string renderParamsMarkdownTable() { return declaredMarkdownTable(renderParamDecls()); }

WorldParams readWorldParams(const YamlReader& r, const WorldParams& defaults) {
  return checked(r, readDeclared(r, worldParamDecls(), defaults), [](const WorldParams& q) { validate(q); });
}

NoiseParams readNoiseParams(const YamlReader& r, const NoiseParams& defaults) {
  return checked(r, readDeclared(r, noiseParamDecls(), defaults), [](const NoiseParams& q) { validate(q); });
}

RenderParams readRenderParams(const YamlReader& r, const RenderParams& defaults) {
  return readDeclared(r, renderParamDecls(), defaults);
}

}  // namespace cp::sim
