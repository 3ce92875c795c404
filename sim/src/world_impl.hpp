#pragma once
// The inside of sim::World, shared by its source files: world.cpp (bodies,
// drive, floor friction, odometry), world_movers.cpp (people and robots
// walking their routes) and world_sensors.cpp (bumper and distance sensors).
#include <box2d/box2d.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "mover_route.hpp"
#include "sim/world.hpp"

namespace cp::sim {

inline b2Vec2 toB2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
inline Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

/// Distance from body-frame point p to the footprint (0 inside).
double footprintDistance(const ObjectSpec& spec, const Vec2& p);

struct World::Impl {
  WorldParams params;
  ObjectSpec spec;  // bodies[pushed].spec
  const OccupancyGrid* map = nullptr;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;     // anchor of the friction joints
  b2Body* obstacles = nullptr;  // static map rectangles
  b2Body* robot = nullptr;
  b2Body* object = nullptr;  // bodies[pushed].body: the object the one-object accessors mean
  int obstacle_fixtures = 0;
  std::uint64_t seed = 0;

  // Movers: kinematic discs walking their routes.
  struct Mover {
    MoverSpec spec;
    MoverRoute route;
    b2Body* body = nullptr;
    bool held = false;      // this substep: a person standing for a robot at rest
    double blocked_s = 0.0;  // s its way has been blocked by a robot or object at rest
  };
  std::vector<Mover> movers;
  std::vector<MoverSpec> mover_specs;

  // Every pushable object (0: the constructor's), each with its floor friction.
  struct Body {
    ObjectSpec spec;
    b2Body* body = nullptr;
    std::vector<std::pair<Vec2, double>> support;  // body frame, weight share
    std::vector<double> across_limit;              // N, extra friction across the easy axis per point
    Vec2 easy_axis_body = Vec2::UnitX();
    bool anisotropic = false;
    bool removed = false;      // taken out of the room (disabled body)
    Vec2 last = Vec2::Zero();  // body origin after the previous substep
    double path = 0.0;         // m the body origin has travelled
  };
  std::vector<Body> bodies;
  int pushed = 0;
  Vec2 robot_last = Vec2::Zero();
  double robot_path = 0.0;  // m the robot's centre has travelled

  // Drive state.
  Twist2 command;
  Vec2 setpoint_lin = Vec2::Zero();  // robot frame, ramped towards the command
  double setpoint_ang = 0.0;
  Vec2 integral_lin = Vec2::Zero();  // world frame, accumulated velocity error x dt
  double integral_ang = 0.0;

  // Time.
  std::uint64_t substeps = 0;
  double requested_time = 0.0;

  // Odometry.
  std::array<double, 3> odo_scale{1.0, 1.0, 1.0};
  double odo_yaw_bias = 0.0;
  std::array<double, 7> odo{};

  void buildObstacles();
  void buildRobot(const Pose2& start);
  Body buildObject(const ObjectSpec& spec, const Pose2& start);
  void substep();
  void applyAnisotropicFriction(Body& b);
  void trackPaths();
  const Body& at(int i) const;
  void drive();
  void integrateOdometry();
  void moveMovers();
  void advanceMovers();
  Vec2 personVelocity(Mover& m, const Vec2& v);
  double robotGap(const Vec2& p, double radius) const;
  double objectGap(const Vec2& p, double radius) const;
  bool touches(const b2Body* other_of_robot) const;
};

}  // namespace cp::sim
