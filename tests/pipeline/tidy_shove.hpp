#pragma once
// The room in which delivering one object shoves another, for the tidy
// tests of every sensing: `first` stands beside `nudged`, and the plan of
// `nudged` must start where it lies after the first push.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pipeline/scene.hpp"
#include "pipeline/tidy_session.hpp"
#include "tidy_scene.hpp"

namespace cp::test {

// Per push: where its plan starts (where the sensing saw the object), where
// the object truly lies at the push's first tick, and how many of its ticks
// carried a camera frame (none with the noise model).
struct PlanStarts : pipeline::SessionObserver {
  void onPlan(const pipeline::PlanInfo& plan) override {
    if (plan.plan && !plan.plan->path.empty()) starts.push_back(plan.plan->path.front()), framed.push_back(0);
  }
  void onTick(const pipeline::TickRecord& tick) override {
    if (truth.size() < starts.size() && tick.state.true_object) truth.push_back(*tick.state.true_object);
    if (!framed.empty() && !tick.state.frame.empty()) ++framed.back();
  }
  std::vector<Vec2> starts, truth;
  std::vector<int> framed;
};

struct Shove {
  double shoved_m = 0;           ///< how far the first push moved `nudged`
  double plan_from_lay_m = 0;    ///< its plan's start from where it then lay
  double plan_from_start_m = 0;  ///< its plan's start from where the room began
};

/// Tidies the two-object room with `opts` (its sensing), `nudged` going to
/// `nudged_goal` ("[x, y]"); both must be delivered, `first` first.
inline Shove tidyWithAShove(const std::string& name, const std::string& nudged_goal, pipeline::TidyOptions opts) {
  const std::string dir = tidyDir(name);
  const pipeline::Scene scene = pipeline::loadScene(writeTidyScene(dir, R"(objects:
  - {tag: 1, name: first, object: large_box, start: [2.0, 2.4, 0.0], goal: [2.0, 3.3]}
  - {tag: 2, name: nudged, object: large_box, start: [2.35, 2.1, 0.5], goal: )" + nudged_goal + "}\n"));
  const pipeline::TidyRoom room = pipeline::tidyRoomOfScene(scene);
  PlanStarts plans;
  opts.push_outputs = false;
  opts.run.observers.push_back(&plans);
  const pipeline::TidyResult r = pipeline::runTidy(scene, room, opts, dir + "/out");
  Shove s;
  EXPECT_EQ(r.delivered, 2) << r.objects[0].reason << " / " << r.objects[1].reason;
  EXPECT_EQ(r.objects[0].order, 0);
  if (plans.starts.size() != 2 || plans.truth.size() != 2) {
    ADD_FAILURE() << plans.starts.size() << " plans, " << plans.truth.size() << " first ticks (2 each expected)";
    return s;
  }
  const Vec2 began = room.objects[1].start.position();
  const Vec2 lay = plans.truth[1];
  s.shoved_m = (lay - began).norm();
  s.plan_from_lay_m = (plans.starts[1] - lay).norm();
  s.plan_from_start_m = (plans.starts[1] - began).norm();
  return s;
}

}  // namespace cp::test
