#pragma once
// The session and skill settings of one push of a tidy run: the scene's,
// with the goal tolerance of a leg (its end is a waypoint: near it is
// enough) or of a receptacle that takes objects away (anywhere well
// inside counts), and the watchdog, timeout and time limit extended by the
// robot's drive to the object (its clock starts at the first tick).
#include "control/params.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/tidy_context.hpp"

namespace cp::pipeline {

enum class TidyPushKind {
  Deliver,  ///< to the object's goal
  Leg,      ///< to the end of the object's next leg
  Aside,    ///< out of another object's way
};

struct TidyPushSettings {
  SessionParams session;
  control::SkillParams skill;
};

/// m from a leg's end that ends it.
constexpr double kLegTolerance = 0.25;

/// Object i's push of `kind` to `target` (its goal `goal`), from `at`.
TidyPushSettings tidyPushSettings(const TidyContext& c, int i, TidyPushKind kind, const Vec2& at, const Vec2& target,
                                  const Vec2& goal);

}  // namespace cp::pipeline
