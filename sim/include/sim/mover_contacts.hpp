#pragma once
// Contacts and clearance between a world's movers and its true robot and
// object: the truth, whatever the sensing saw. A contact is a mover within
// kContactTolerance of the robot or the object while that one moves towards
// it (the simulated people, like real ones, stop for a robot at rest rather
// than walk into it), counted once per approach. eval counts them per trial,
// sim-server over its whole run (GET /sim/movers).
#include <limits>
#include <vector>

#include "sim/world.hpp"

namespace cp::sim {

/// m: a disc this close (touching, give or take the physics' contact slop).
constexpr double kContactTolerance = 0.01;

class MoverContactTally {
 public:
  /// The discs checked: the robot's, and the object's bounding circle.
  MoverContactTally(double robot_radius, double object_radius)
      : robot_radius_(robot_radius), object_radius_(object_radius) {}
  /// Looks at the world as it is now (call after each step).
  void update(const World& world);
  int contacts() const { return contacts_; }
  /// m, the smallest gap seen between a mover and the robot or the object;
  /// infinite while no mover was seen.
  double minGap() const { return min_gap_; }

 private:
  double robot_radius_, object_radius_;
  int contacts_ = 0;
  double min_gap_ = std::numeric_limits<double>::infinity();
  std::vector<bool> touching_;  ///< per mover: in contact at the last update
};

}  // namespace cp::sim
