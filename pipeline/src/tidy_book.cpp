#include "pipeline/tidy_book.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/telemetry.hpp"
#include "pipeline/receptacle_slots.hpp"
#include "pipeline/tidy_console.hpp"
#include "pipeline/tidy_order.hpp"
#include "pipeline/tidy_take_away.hpp"

namespace cp::pipeline {

TidyBook::TidyBook(const TidyRoom& room, const TidyOptions& opts) : room_(room), attempts_(opts.attempts) {
  const std::size_t n = room.objects.size();
  status_.assign(n, TidyStatus::Pending);
  clearings_.assign(n, 0);
  legs_.assign(n, 0);
  result_.objects.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ObjectOutcome& o = result_.objects[i];
    o.name = room.objects[i].name;
    o.tag = room.objects[i].tag;
    o.mass_kg = room.objects[i].spec.mass;
    o.delivered_at_s = kNaN;
  }
  if (room.receptacle && !room.receptacle->takes_away) {
    double r = 0.0;
    for (const TidyObject& o : room.objects)
      if (!o.goal) r = std::max(r, o.radius());
    slots_ = receptacleSlots(*room.receptacle, r, opts.slot_gap);
    slot_taken_.assign(slots_.size(), false);
  }
  room_centre_ = room.map.origin.transformToWorld(Vec2(0.5 * room.map.widthMetres(), 0.5 * room.map.heightMetres()));
}

std::optional<Vec2> TidyBook::goalOf(int i) const {
  const TidyObject& o = room_.objects[static_cast<std::size_t>(i)];
  if (o.goal) return *o.goal;
  if (room_.receptacle->takes_away) return room_.receptacle->centre();
  const std::optional<int> s = deepestFreeSlot(slots_, slot_taken_, room_centre_);
  if (!s) return std::nullopt;
  return slots_[static_cast<std::size_t>(*s)];
}

std::optional<int> TidyBook::slotOf(int i) const {
  if (room_.objects[static_cast<std::size_t>(i)].goal || room_.receptacle->takes_away) return std::nullopt;
  return deepestFreeSlot(slots_, slot_taken_, room_centre_);
}

int TidyBook::pick(const TidyWorld& world) {
  for (std::size_t i = 0; i < status_.size(); ++i) takenAwayMeanwhile(world, static_cast<int>(i));
  if (continuing_ >= 0) {
    const int i = continuing_;
    continuing_ = -1;
    if (status(i) == TidyStatus::Pending) return i;
  }
  for (int tries = 0; tries < attempts_; ++tries) {
    std::vector<TidyCandidate> c;
    for (std::size_t i = 0; i < status_.size(); ++i) {
      if (status_[i] != TidyStatus::Pending || result_.objects[i].attempts != tries) continue;
      const Vec2 at = world.objectCentre(static_cast<int>(i));
      if (const auto g = goalOf(static_cast<int>(i))) c.push_back({static_cast<int>(i), at, *g});
      else giveUp(static_cast<int>(i), "no free place left in the receptacle");
    }
    if (!c.empty()) return nextToDeliver(world.robotPose().position(), c);
  }
  return -1;
}

void TidyBook::giveUp(int i, const std::string& why) {
  status_[static_cast<std::size_t>(i)] = TidyStatus::GivenUp;
  outcome(i).reason = why;
  spdlog::warn("tidy: {} not delivered: {}", room_.objects[static_cast<std::size_t>(i)].name, why);
}

void TidyBook::failed(int i, const std::string& why) {
  ObjectOutcome& o = outcome(i);
  o.reason = why;
  if (o.attempts >= attempts_) giveUp(i, why);
  else spdlog::info("tidy: {} skipped for now ({}); tried again later", o.name, why);
}

void TidyBook::delivered(int i, double t, std::optional<int> slot) {
  ObjectOutcome& out = outcome(i);
  status_[static_cast<std::size_t>(i)] = TidyStatus::Delivered;
  out.delivered = true;
  out.reason.clear();
  out.order = result_.delivered++;
  out.delivered_at_s = t;
  if (slot) slot_taken_[static_cast<std::size_t>(*slot)] = true;
}

void TidyBook::continueWithLeg(int i) {
  --outcome(i).attempts;
  ++legs_[static_cast<std::size_t>(i)];
  continuing_ = i;
}

bool TidyBook::takenAwayMeanwhile(const TidyWorld& world, int i) {
  if (!world.objectRemoved(i)) return false;
  if (status(i) != TidyStatus::Pending) return true;
  const std::string& name = room_.objects[static_cast<std::size_t>(i)].name;
  if (!takenAwayWhenDelivered(room_, i)) {
    giveUp(i, "taken out of the room");
    return true;
  }
  delivered(i, world.time(), std::nullopt);
  outcome(i).shoved_in = true;
  spdlog::info("tidy: {} delivered by another's push: shoved into the receptacle and taken away ({} of {}) at "
               "t={:.1f} s",
               name, result_.delivered, size(), world.time());
  return true;
}

void TidyBook::wayCleared(int i) {
  ++clearings_[static_cast<std::size_t>(i)];
  --outcome(i).attempts;
}

std::vector<ui::RoomObjectView> TidyBook::queueView(int pushing, const std::vector<Vec2>& at) const {
  std::vector<TidyQueueEntry> entries;
  for (std::size_t j = 0; j < room_.objects.size(); ++j)
    entries.push_back({&result_.objects[j], room_.objects[j].radius(), at[j], status_[j] == TidyStatus::GivenUp});
  return tidyQueueView(entries, pushing);
}

}  // namespace cp::pipeline
