#pragma once
// The books of a tidy run: every object's status (waiting, delivered, given
// up) and outcome, its goal (its own, the receptacle's centre when delivered
// objects are taken away, else the receptacle's deepest free slot), which
// object is pushed next (the one whose next leg follows at once, then those
// not yet tried by tidy_order.hpp, then those tried once; none the room
// took away meanwhile), and the console's view of the queue.
#include <optional>
#include <string>
#include <vector>

#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_session.hpp"
#include "pipeline/tidy_world.hpp"
#include "ui/console_data.hpp"

namespace cp::pipeline {

enum class TidyStatus { Pending, Delivered, GivenUp };

class TidyBook {
 public:
  /// `room` must outlive the book.
  TidyBook(const TidyRoom& room, const TidyOptions& opts);

  /// The next object to push, from where `world` has them and its robot;
  /// objects left without a goal (the receptacle full) are given up on the
  /// way. -1 when none is left.
  int pick(const TidyWorld& world);
  /// Object i's goal now; nullopt when the receptacle has no free slot left.
  std::optional<Vec2> goalOf(int i) const;
  /// The receptacle slot a push of object i to its goal takes (nullopt:
  /// its own goal, or a receptacle that takes objects away).
  std::optional<int> slotOf(int i) const;

  /// Object i's push failed: skipped for now, or given up after its last attempt.
  void failed(int i, const std::string& why);
  void giveUp(int i, const std::string& why);
  /// Object i is in: at `t` s, into `slot` when it took one.
  void delivered(int i, double t, std::optional<int> slot);
  /// Object i's next leg is pushed at once, as no attempt of its own.
  void continueWithLeg(int i);
  /// A way was cleared for object i: its attempt is given back.
  void wayCleared(int i);
  /// Object i, still waiting, was taken out of the room by `world` though
  /// no push of its own delivered it (another's push shoved it into a
  /// receptacle that takes objects away, and the room took it): counted
  /// delivered by that shove (at `world`'s time now, when it was noticed)
  /// and never pushed again; one not bound for such a receptacle is given
  /// up. True when object i is out of the room.
  bool takenAwayMeanwhile(const TidyWorld& world, int i);

  TidyStatus status(int i) const { return status_[static_cast<std::size_t>(i)]; }
  int legs(int i) const { return legs_[static_cast<std::size_t>(i)]; }
  int clearings(int i) const { return clearings_[static_cast<std::size_t>(i)]; }
  ObjectOutcome& outcome(int i) { return result_.objects[static_cast<std::size_t>(i)]; }
  TidyResult& result() { return result_; }
  const TidyResult& result() const { return result_; }
  std::size_t size() const { return status_.size(); }

  /// The console's queue: every object where `at` says, `pushing` (or -1) now.
  std::vector<ui::RoomObjectView> queueView(int pushing, const std::vector<Vec2>& at) const;

 private:
  const TidyRoom& room_;
  int attempts_;
  std::vector<TidyStatus> status_;
  std::vector<int> clearings_;
  std::vector<int> legs_;
  int continuing_ = -1;  // the object whose next leg follows at once; -1 none
  std::vector<Vec2> slots_;
  std::vector<bool> slot_taken_;
  Vec2 room_centre_ = Vec2::Zero();
  TidyResult result_;
};

}  // namespace cp::pipeline
