#pragma once
// One push of a tidy run (pipeline/README.md, "Tidying a room"): object i
// planned among the others (tidy_push_plan.hpp; no corridor: the way
// cleared, tidy_clear_way.hpp, or the object skipped), the robot driven to
// it (tidy_drive.hpp), an ordinary PushSession to its goal, the end of its
// next leg, or a spot out of another's way, and the outcome booked
// (tidy_push_outcome.hpp).
#include <optional>

#include "pipeline/tidy_context.hpp"

namespace cp::pipeline {

/// Pushes object i to its goal, or (`aside`) out of another's way: then it
/// is no attempt of its own and never counts as delivered.
void pushObject(TidyContext& c, int i, std::optional<Vec2> aside = std::nullopt);

}  // namespace cp::pipeline
