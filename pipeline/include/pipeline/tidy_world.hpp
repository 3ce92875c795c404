#pragma once
// What a tidy run asks of the room it tidies, besides looking at it
// (tidy_sensing.hpp): the room's clock, where each object lies and how far
// it has travelled, which were taken away, the robot's pose and path, and a
// driver for the robot during a push and between pushes. The simulated
// world is the first kind (tidy_sim_world.hpp); a live room (the robot over
// REST, the objects seen by the camera) is the second.
#include <memory>

#include "core/geometry.hpp"
#include "robot_io/driver.hpp"

namespace cp::pipeline {

class TidyWorld {
 public:
  virtual ~TidyWorld() = default;
  /// s on the room's clock (the simulated world's time in lockstep).
  virtual double time() const = 0;
  virtual int objectCount() const = 0;
  /// Object i's bounding radius, m.
  virtual double objectRadius(int i) const = 0;
  /// Where object i's bounding-circle centre lies (what the order, the
  /// receptacle's judge and the outcomes go by).
  virtual Vec2 objectCentre(int i) const = 0;
  /// m object i has travelled since the run began (the effort's l_i).
  virtual double objectPath(int i) const = 0;
  /// Object i was taken out of the room (removeObject).
  virtual bool objectRemoved(int i) const = 0;
  /// Object i was delivered into a receptacle that takes it away.
  virtual void removeObject(int i) = 0;
  /// Object i is the one pushed next (the one the push's state source tracks).
  virtual void setPushedObject(int i) = 0;
  virtual Pose2 robotPose() const = 0;
  /// m the robot's centre has travelled since the run began.
  virtual double robotPath() const = 0;
  /// A driver commanding the robot (a push's session, the drive between
  /// pushes, backing out); valid while the world lives.
  virtual std::unique_ptr<robot_io::Driver> driver() = 0;
};

}  // namespace cp::pipeline
