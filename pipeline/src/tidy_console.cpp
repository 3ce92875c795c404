#include "pipeline/tidy_console.hpp"

#include <algorithm>

namespace cp::pipeline {

namespace {

// Queue rank of a status: what the operator looks for first comes first.
int rank(const std::string& status) {
  if (status == "pushing") return 0;
  if (status == "waiting") return 1;
  if (status == "skipped") return 2;
  if (status == "delivered") return 3;
  return 4;  // not delivered
}

}  // namespace

std::vector<ui::RoomObjectView> tidyQueueView(const std::vector<TidyQueueEntry>& entries, int pushing) {
  std::vector<ui::RoomObjectView> views;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const TidyQueueEntry& e = entries[i];
    const ObjectOutcome& o = *e.outcome;
    ui::RoomObjectView v;
    v.name = o.name;
    v.position = e.position;
    v.radius = e.radius;
    if (static_cast<int>(i) == pushing) v.status = "pushing";
    else if (o.delivered) v.status = "delivered";
    else if (e.given_up) v.status = "not delivered";
    else if (o.attempts > 0) v.status = "skipped";
    else v.status = "waiting";
    if (o.delivered) v.order = o.order + 1;
    if (v.status == "skipped" || v.status == "not delivered") v.reason = o.reason;
    views.push_back(std::move(v));
  }
  std::stable_sort(views.begin(), views.end(), [](const ui::RoomObjectView& a, const ui::RoomObjectView& b) {
    const int ra = rank(a.status), rb = rank(b.status);
    if (ra != rb) return ra < rb;
    return ra == 3 && a.order < b.order;  // the delivered ones in their order
  });
  return views;
}

}  // namespace cp::pipeline
