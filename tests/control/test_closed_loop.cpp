// Closed loop in control's Box2D check world (checkworld/): the skill delivers
// objects along the paper's paths. Fixed seeds; prints what it measured.
#include <gtest/gtest.h>

#include "checkworld/box2d_push_world.hpp"
#include "control/controller_factory.hpp"

using namespace cp::control;

namespace {
int deliveries(const std::string& controller, const std::vector<cp::Vec2>& path, double width, int* successes,
               const SkillParams& params = SkillParams{}) {
  auto ctrl = makeController(controller, params);
  int delivered = 0;
  *successes = 0;
  for (const auto& obj : cp::checkworld::standardObjects()) {
    cp::checkworld::TrialSpec spec;
    spec.path = path;
    spec.width = width;
    spec.object = obj;
    spec.seed = 42;
    const auto r = cp::checkworld::runTrial(*ctrl, spec);
    std::printf("%s w=%.1f %-12s %s (%s) t=%.0fs err=%.3f max violation %.3f m\n", controller.c_str(), width,
                obj.name.c_str(), r.end_state.c_str(), r.reason.c_str(), r.time, r.final_error, r.max_violation);
    delivered += r.delivered;
    *successes += r.delivered && !r.violated;
  }
  return delivered;
}
}  // namespace

TEST(ClosedLoop, OursDeliversAlongTheStraightPath) {
  int ok = 0;
  const int delivered = deliveries("ours", cp::checkworld::straightPath(), 1.4, &ok);
  EXPECT_GE(delivered, 4);
  EXPECT_GE(ok, 4);
}

TEST(ClosedLoop, OursDeliversAlongTheSinePath) {
  int ok = 0;
  const int delivered = deliveries("ours", cp::checkworld::sinePath(), 1.4, &ok);
  EXPECT_GE(delivered, 4);
  EXPECT_GE(ok, 4);
}

TEST(ClosedLoop, PaperDeliversAlongTheStraightWideCorridor) {
  // Delivery is judged on the true position: the paper's skill stops 3 cm
  // inside the tolerance here so that 5 mm noise does not decide the outcome.
  SkillParams p;
  p.done_margin = 0.03;
  int ok = 0;
  const int delivered = deliveries("paper", cp::checkworld::straightPath(), 1.8, &ok, p);
  EXPECT_GE(delivered, 2);
}
