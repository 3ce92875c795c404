#pragma once
// The simulated room a tidy run tidies (lockstep): sim::World holding every
// object of the room, object i of the room as the world's object i, behind
// the TidyWorld interface; its robot is driven through worldDriver.
#include <memory>

#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_world.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

class SimTidyWorld : public TidyWorld {
 public:
  /// The world of `room` (makeTidyWorld); `room` must outlive it.
  SimTidyWorld(const TidyRoom& room, const sim::WorldParams& params, std::uint64_t seed);

  double time() const override;
  int objectCount() const override;
  double objectRadius(int i) const override;
  Vec2 objectCentre(int i) const override;  ///< the truth
  double objectPath(int i) const override;
  bool objectRemoved(int i) const override;
  void removeObject(int i) override;
  void setPushedObject(int i) override;
  Pose2 robotPose() const override;
  double robotPath() const override;
  std::unique_ptr<robot_io::Driver> driver() override;

  /// The world itself (the sensing models read it).
  sim::World& world() { return *world_; }

 private:
  std::unique_ptr<sim::World> world_;
};

}  // namespace cp::pipeline
