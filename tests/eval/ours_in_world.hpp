// `ours` (the product's default skill) set up to push an object along the
// paper protocol's sine at w = 1.4 m in sim::World, stepped directly by the
// test: the object at the path's start (the origin) with yaw start_yaw, the
// robot behind it along the path's start tangent with a 5 cm gap, world
// seed 1. Shared by the closed-loop learning tests (test_closed_loop.cpp,
// test_rail_push.cpp), which read what `ours` learned on every tick.
#pragma once

#include <memory>

#include "control/controller_factory.hpp"
#include "control/reactive_controller.hpp"
#include "eval/protocol.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::test {

class OursInWorld {
 public:
  OursInWorld(const sim::ObjectSpec& spec, double start_yaw)
      : path_(eval::protocolPath("sine")),
        controller_(control::makeController("ours", control::SkillParams{})),
        ours_(dynamic_cast<control::ReactivePushController&>(*controller_)),
        world_(startWorld(spec, start_yaw)) {
    controller_->reset(Corridor(path_, 1.4, sim::WorldParams{}.robot_radius, spec.bounding_radius), path_.back());
  }

  control::PushController& controller() { return *controller_; }
  /// The same controller as what it is (the constructor throws std::bad_cast,
  /// failing the test, when "ours" is no longer a ReactivePushController).
  control::ReactivePushController& ours() { return ours_; }
  sim::World& world() { return world_; }

 private:
  sim::World startWorld(const sim::ObjectSpec& spec, double start_yaw) const {
    const sim::WorldParams wp;
    const Vec2 behind = -(wp.robot_radius + spec.bounding_radius + 0.05) * path_.tangentAt(0.0);
    return sim::World(wp, spec, nullptr, Pose2{behind.x(), behind.y(), 0.0}, Pose2{0.0, 0.0, start_yaw}, 1);
  }

  Path path_;
  std::unique_ptr<control::PushController> controller_;
  control::ReactivePushController& ours_;
  sim::World world_;
};

}  // namespace cp::test
