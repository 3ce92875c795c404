#pragma once
// `ours` with parameters `p` pushing `obj` along the check world's sine in a
// corridor 1.0 m wide (seed 42): the closed-loop tests of the robot's and
// the object's room at w = 1.0 m run this one trial.
#include "checkworld/box2d_push_world.hpp"
#include "control/controller_factory.hpp"

namespace cp::control_test {

inline checkworld::TrialResult narrowSineTrial(const checkworld::ObjectSpec& obj, const control::SkillParams& p) {
  auto ctrl = control::makeController("ours", p);
  checkworld::TrialSpec spec;
  spec.path = checkworld::sinePath();
  spec.width = 1.0;
  spec.object = obj;
  spec.seed = 42;
  return checkworld::runTrial(*ctrl, spec);
}

}  // namespace cp::control_test
