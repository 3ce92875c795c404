#pragma once
// The simulated planar world seen from above: a Robotino-like disc robot,
// pushable objects (one, or a room of them to tidy) with distributed floor
// friction, and static obstacles from an occupancy map. Box2D 2.4 with zero
// gravity does the rigid-body contacts; floor friction is Coulomb friction at
// support points of each object's footprint (b2FrictionJoints to a static ground body, plus an across-axis
// impulse for anisotropic objects), so offset centres of mass, uneven
// friction and wheeled objects behave as they should.
//
// Deterministic: the same parameters, start poses, seed and sequence of
// setCommand/step calls give bit-identical states (single thread, fixed
// substeps, seeded noise). Box2D is hidden behind a pimpl: users do not need
// its headers.
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "core/moving_obstacles.hpp"
#include "core/occupancy_grid.hpp"
#include "sim/mover.hpp"
#include "sim/object_set.hpp"

namespace cp::sim {

/// Every tunable of the world, with the Robotino-like defaults.
struct WorldParams {
  // --- robot body ---
  double robot_radius = 0.23;  ///< m, the disc (Robotino: 0.23 m)
  double robot_mass = 20.0;    ///< kg (Robotino ~20 kg)
  // --- drive (what the omnidrive's wheel controllers do with a command) ---
  double max_linear_accel = 1.0;     ///< m/s^2, ramp limit of the velocity setpoint
  double max_angular_accel = 4.0;    ///< rad/s^2, ramp limit of the yaw-rate setpoint
  double max_speed = 0.6;            ///< m/s, commands beyond are clamped (hardware limit)
  double max_angular_speed = 2.5;    ///< rad/s, commands beyond are clamped
  /// N, most traction the wheels give: a robot pushing an object whose floor
  /// friction needs more than this slows down (a heavy object stops it).
  double max_drive_force = 250.0;
  double max_drive_torque = 40.0;    ///< N m, likewise for turning
  /// s, integral time of the velocity loop: removes the steady-state speed
  /// loss under a pushing load (the proportional part is dead-beat).
  double drive_integral_time = 0.05;
  // --- floor and contacts ---
  /// Multiplies every object's floor friction coefficient (1 = as in
  /// objects.yaml). 0.7 ~ tiles, 1.3 ~ carpet: the paper tested both.
  double floor_friction_scale = 1.0;
  double gravity = 9.81;             ///< m/s^2, for the normal loads of floor friction
  double obstacle_friction = 0.3;    ///< Coulomb coefficient robot/object against walls
  /// When true, the map edge is a wall (cells outside the map are blocked, as
  /// OccupancyGrid::blocked() says), so nothing leaves the map.
  bool map_border_walls = true;
  int max_support_points = 25;       ///< cap on friction points per object (cost per substep)
  // --- integration ---
  double physics_dt = 0.005;         ///< s, fixed substep; step(dt) runs round(dt / physics_dt) of them
  int velocity_iterations = 8;       ///< Box2D solver iterations
  int position_iterations = 3;
  // --- odometry (integrated from the simulated wheel motion) ---
  /// Per-run scale error of the measured wheel speeds, 1-sigma (0.01 = 1 %),
  /// drawn once per axis from the seed.
  double odometry_scale_sigma = 0.01;
  /// Per-run gyro-like yaw-rate bias, rad/s, 1-sigma, drawn once from the seed.
  double odometry_yaw_bias_sigma = 0.002;
  /// true: odometry starts at [0, 0, 0] like a freshly booted Robotino;
  /// false: it starts at the robot's start pose (world frame).
  bool odometry_starts_at_zero = true;
  // --- distance sensors (the Robotino's 9 infrared sensors on its rim) ---
  /// m from the robot's surface: the Robotino's Sharp sensors see 0.04 to
  /// ~0.30 m; beyond, a reading says nothing is there (reads this value).
  double distance_sensor_range = 0.30;
  /// m, 1-sigma white noise on a reading that sees something (0 = exact),
  /// seeded by the world's seed, the substep and the sensor.
  double distance_sensor_noise = 0.0;
  // --- movers (people, a second robot) ---
  /// m: a person does not walk closer than this to the surface of a robot
  /// (or an object) that stands still; it waits until it moves again.
  double person_yield_margin = 0.10;
  /// m/s: the robot (its rim: linear speed + |yaw rate| x radius) and the
  /// object count as standing still below this.
  double rest_speed = 0.02;
  /// s a person stands for a robot (or object) at rest in its way before it
  /// walks around it along its surface, keeping the margin.
  double person_patience = 2.0;
};

/// Throws cp::InputError naming the parameter when a value is out of range.
void validate(const WorldParams& params);

class World {
 public:
  /// `object` is copied. `map` may be null (no obstacles) and must outlive
  /// the World otherwise. Poses are world frame: the robot's centre and
  /// heading; the object's body origin and heading. Throws cp::InputError on
  /// bad parameters or non-finite poses.
  World(const WorldParams& params, const ObjectSpec& object, const OccupancyGrid* map, const Pose2& robot_start,
        const Pose2& object_start, std::uint64_t seed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The omnidrive command in the robot frame (vx, vy m/s; wz rad/s), held
  /// until the next call, like POST /data/omnidrive. Clamped to max_speed /
  /// max_angular_speed; non-finite values are treated as a stop.
  void setCommand(const Twist2& cmd_robot_frame);
  /// Advances by dt seconds in fixed substeps of physics_dt (the remainder is
  /// carried to the next call, so many small steps add up exactly).
  void step(double dt);
  double time() const;  ///< s since construction (substeps x physics_dt)

  Pose2 robotPose() const;
  Twist2 robotVelocity() const;  ///< true velocity, robot frame
  Twist2 command() const;        ///< the clamped command in force
  Pose2 objectPose() const;      ///< body origin and heading, world
  Vec2 objectCentre() const;     ///< bounding-circle centre, world
  double objectRadius() const;   ///< bounding-circle radius
  /// Velocity of the object's body origin (world frame) and its yaw rate.
  Twist2 objectVelocityWorld() const;

  /// [x, y, phi, vx, vy, omega, seq] like Robotino's GET /data/odometry:
  /// pose integrated from the measured wheel motion (seeded scale error and
  /// yaw bias), velocities in the robot frame, seq counts substeps.
  std::array<double, 7> odometry() const;
  /// The bumper ring at the robot's base rim: pressed by any contact of
  /// the robot's body with a wall or a mover. Pushing the object is not a
  /// bumper hit (the object touches the robot where it pushes: the pipeline
  /// would otherwise stop every push).
  bool bumperPressed() const;
  bool bumper() const;               ///< the same as bumperPressed()
  bool robotObjectContact() const;   ///< robot touching the object
  bool objectObstacleContact() const;  ///< object touching an obstacle (map wall)

  /// The robot's 9 infrared distance sensors (sensor i at bearing i x 40
  /// deg from its front, counter-clockwise), each a ray from the robot's
  /// rim against walls, the object and the movers: distance from the
  /// robot's surface to the first thing it meets, distance_sensor_range when
  /// nothing within it (0 when something touches the rim).
  std::vector<cp::RangeReading> rangeReadings() const;

  // --- movers ---
  /// Adds a person or a second robot walking its route from now on (a
  /// kinematic body: it blocks the robot and the object, they do not push
  /// it). Returns its index in movers(). Throws cp::InputError naming the
  /// mover on a bad value or a start that overlaps the robot or the object.
  int addMover(const MoverSpec& spec);
  /// Every mover's ground truth, in the order added.
  std::vector<MoverState> movers() const;
  /// What each mover was given, in the order added.
  const std::vector<MoverSpec>& moverSpecs() const;
  /// Adds every mover of `running` as it is now: where it stands, how fast
  /// it goes, how far along its route (delay, leg, pause) and how long it has
  /// waited for a robot at rest (a copy of a running world, eval's oracle).
  /// Not checked against this world's robot and object.
  void addMoversOf(const World& running);

  // --- several objects (a room to tidy; world_objects.cpp) ---
  /// Adds another pushable object, its body origin at `pose`; returns its
  /// index (the constructor's object is 0). Throws cp::InputError naming the
  /// object when its bounding circle overlaps the robot or another object's,
  /// or the pose is not finite.
  int addObject(const ObjectSpec& spec, const Pose2& pose);
  int objectCount() const;
  /// Object i's body origin and heading; its bounding circle; its spec. An
  /// object taken away keeps the pose it had. InputError for a bad index.
  Pose2 objectPose(int i) const;
  Vec2 objectCentre(int i) const;
  double objectRadius(int i) const;
  const ObjectSpec& object(int i) const;
  /// m object i's body origin has travelled since it was added; the robot's
  /// centre since construction (the interaction effort weighs each by its mass).
  double objectPath(int i) const;
  double robotPath() const;
  /// The object the one-object accessors (objectPose(), object(), the
  /// contacts, supportPoints(), the sensing models, the renderer's object
  /// tag, movers yielding) mean: 0 unless set. InputError for a bad index.
  void setPushedObject(int i);
  int pushedObject() const;
  /// Takes object i out of the room (a box delivered into a receptacle that
  /// takes it away): it no longer collides, nor do the sensors see it.
  void removeObject(int i);
  bool objectRemoved(int i) const;

  const ObjectSpec& object() const;
  const WorldParams& params() const;
  const OccupancyGrid* map() const;

  // --- scenario helpers (tests, scripted disturbances) ---
  /// Sets the object's velocity (body origin, world frame) and yaw rate.
  void setObjectVelocity(const Vec2& v_world, double yaw_rate);
  void setObjectPose(const Pose2& pose);
  /// Sets the robot's velocity (robot frame) and the drive's setpoints to it,
  /// as if the wheels had been turning at that speed (a copy of a running
  /// world, eval's oracle): non-finite values are treated as a stop.
  void setRobotVelocity(const Twist2& v_robot_frame);
  /// Number of static obstacle fixtures (merged map rectangles + border).
  int obstacleFixtureCount() const;
  /// Support points of the floor friction, body frame, and their share of the weight (sums to 1).
  const std::vector<std::pair<Vec2, double>>& supportPoints() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::sim
