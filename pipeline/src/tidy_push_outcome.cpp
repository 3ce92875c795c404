#include "pipeline/tidy_push_outcome.hpp"

#include <spdlog/spdlog.h>

#include "pipeline/tidy_take_away.hpp"

namespace cp::pipeline {

namespace {

// Object i's push to its goal succeeded: an object with a goal of its own by
// the session's judge (goal tolerance); one bound for the receptacle once
// its centre lies inside.
bool reachedGoal(const TidyContext& c, int i, const SessionResult& r) {
  if (!boundForReceptacle(c.room, i)) return r.delivered;
  return insideReceptacle(c.room, i, c.world.objectCentre(i));
}

}  // namespace

void recordTidyPush(TidyContext& c, int i, int k, TidyPushKind kind, std::optional<int> slot,
                    const SessionResult& r, const StaticContactWatch& contact) {
  TidyResult& result = c.book.result();
  ObjectOutcome& out = c.book.outcome(i);
  out.push_time_s += r.time_s;
  out.corridor_violated = out.corridor_violated || r.corridor_violated;
  result.corridor_violated = result.corridor_violated || r.corridor_violated;
  out.static_violations_circle += contact.touchedCircle() ? 1 : 0;
  result.static_violations_circle += contact.touchedCircle() ? 1 : 0;
  if (contact.touched()) {
    ++out.static_violations;
    ++result.static_violations;
    spdlog::info("tidy: push {} reached into a wall or obstacle: {}", k, contact.describe());
  } else if (r.corridor_violated) {
    ++result.edge_violations;
  }
  if (r.runtime_fault) {
    result.runtime_fault = true;
    result.fault = r.reason;
    return;
  }
  if (r.stopped_by_operator) {
    result.stopped_by_operator = true;
    return;
  }
  const TidyObject& obj = c.room.objects[static_cast<std::size_t>(i)];
  if (kind == TidyPushKind::Aside) {
    spdlog::info("tidy: {} pushed aside ({}, {:.2f} m from the spot)", obj.name, r.end_state, r.final_error_m);
    return;
  }
  if (kind == TidyPushKind::Leg) {
    if (!r.delivered) {
      c.book.failed(i, "leg " + r.end_state + ": " + r.reason + fmt::format(" ({:.2f} m from its end)", r.final_error_m));
      return;
    }
    // At the leg's end: the next leg (planned from where it now lies) at once.
    c.book.continueWithLeg(i);
    return;
  }
  if (!reachedGoal(c, i, r)) {
    c.book.failed(i, "push " + r.end_state + ": " + r.reason + fmt::format(" ({:.2f} m from the goal)", r.final_error_m));
    return;
  }
  c.book.delivered(i, c.world.time(), slot);
  if (takenAwayWhenDelivered(c.room, i)) c.world.removeObject(i);
  spdlog::info("tidy: {} delivered ({} of {}) at t={:.1f} s", obj.name, result.delivered, c.book.size(), c.world.time());
}

}  // namespace cp::pipeline
