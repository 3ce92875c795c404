#pragma once
// What one push of a tidy run leaves in the books: its time and
// violations (a reach into a wall, a column or the divider counted apart
// from one only past the corridor's edge), a fault or the operator's stop
// (the run ends), and for the object: the next leg at once, skipped or
// given up, or delivered (then taken away when the receptacle says so).
#include <optional>
#include <string>

#include "pipeline/push_session.hpp"
#include "pipeline/static_contact.hpp"
#include "pipeline/tidy_context.hpp"
#include "pipeline/tidy_push_settings.hpp"

namespace cp::pipeline {

/// Push number `k` of object i (`kind`, taking `slot` of the receptacle
/// when it delivers) ended with `r`; `contact` watched it.
void recordTidyPush(TidyContext& c, int i, int k, TidyPushKind kind, std::optional<int> slot,
                    const SessionResult& r, const StaticContactWatch& contact);

}  // namespace cp::pipeline
