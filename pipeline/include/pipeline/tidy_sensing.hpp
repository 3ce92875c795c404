#pragma once
// How a tidy run senses its room: where each object lies as the room is
// looked at before a plan, and the state source each push runs on. The
// noisy and perfect kinds read the world's truth (plus the noise model's
// noise); the vision kind the rendered overhead camera through the real
// perception (tidy_vision_sensing.hpp).
#include <memory>
#include <string>

#include "core/geometry.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tick_state.hpp"
#include "pipeline/tidy_room.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

class TidySensing {
 public:
  virtual ~TidySensing() = default;
  /// Where object j (its index in the world) lies as the room is looked at
  /// now; throws RuntimeFault when it cannot be seen.
  virtual Vec2 sensed(int j) = 0;
  /// The state source of push number `k`, which pushes object `pushed`; the
  /// distance sensors' readings ending on another object of the room are
  /// dropped (room_range_filter.hpp). Valid until the next call.
  virtual StateSource& pushSource(int k, int pushed) = 0;
};

/// InputError naming --sensing unless `sensing` is one tidy runs on.
void checkTidySensing(const std::string& sensing);

/// `sensing` is noisy, perfect or vision (anything else: InputError naming
/// --sensing; vision without an overhead camera in the scene too). `room`
/// is the world's (object i of the room is its object i); both must outlive
/// the result.
std::unique_ptr<TidySensing> makeTidySensing(const std::string& sensing, const Scene& scene, const TidyRoom& room,
                                             sim::World& world);

}  // namespace cp::pipeline
