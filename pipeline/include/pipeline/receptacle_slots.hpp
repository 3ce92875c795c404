#pragma once
// Places inside a receptacle that keeps what is delivered into it: a square
// grid of slots, each holding one object's disc wholly inside, filled
// deepest first (farthest from the room's centre) so that the objects
// delivered later still find their way to a free slot.
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "pipeline/room_objects.hpp"

namespace cp::pipeline {

/// Slot centres for discs of `radius` with `gap` between neighbours (grid
/// pitch 2 radius + gap), each disc inside the receptacle. Empty when not
/// even one fits.
std::vector<Vec2> receptacleSlots(const Receptacle& receptacle, double radius, double gap);

/// The free slot (taken[i] false) farthest from `room_centre`; nullopt when
/// every slot is taken.
std::optional<int> deepestFreeSlot(const std::vector<Vec2>& slots, const std::vector<bool>& taken,
                                   const Vec2& room_centre);

}  // namespace cp::pipeline
