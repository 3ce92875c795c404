#pragma once
// What the operator's console shows of a tidy run (ui's Room panel and the
// map): every object with its status, in queue order — the one pushed now,
// those still to come, those skipped for now (tried again later), the
// delivered ones by their order, and those given up with why.
#include <vector>

#include "core/geometry.hpp"
#include "pipeline/tidy_session.hpp"
#include "ui/console_data.hpp"

namespace cp::pipeline {

struct TidyQueueEntry {
  const ObjectOutcome* outcome = nullptr;  ///< name, delivered, order, attempts, reason
  double radius = 0.1;
  Vec2 position = Vec2::Zero();  ///< where it was last seen
  bool given_up = false;         ///< no further attempt will be made
};

/// The entries' views in queue order; `pushing` is the index (into
/// `entries`) of the object pushed now, -1 for none.
std::vector<ui::RoomObjectView> tidyQueueView(const std::vector<TidyQueueEntry>& entries, int pushing);

}  // namespace cp::pipeline
