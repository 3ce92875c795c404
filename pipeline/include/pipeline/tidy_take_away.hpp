#pragma once
// Which objects of a room count as delivered into its receptacle, and which
// the receptacle then takes out of the room (`takes_away: true`, the
// Bench-Push rule): the one rule for `tidy` (judged after the push that
// brought the object in) and for the world `sim-server` serves (judged once
// the object rests inside, whoever pushed it there).
#include <functional>

#include "core/geometry.hpp"
#include "pipeline/tidy_room.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

/// Object i goes to the receptacle: it has no goal of its own and the room
/// has a receptacle.
bool boundForReceptacle(const TidyRoom& room, int i);

/// Object i, its centre at `centre`, is inside the receptacle it is bound for.
bool insideReceptacle(const TidyRoom& room, int i, const Vec2& centre);

/// Object i, once delivered, is taken out of the room.
bool takenAwayWhenDelivered(const TidyRoom& room, int i);

/// For a served world whose object i is the room's object i: run after
/// every step, it removes each object the receptacle takes away once its
/// centre has lain inside, moving less than 1 cm, for `rest_s` seconds of
/// simulated time (a box still being shoved in is left alone: the camera
/// and the pushing session would lose it mid-push). The world's pushed
/// object, when taken, becomes the first one still in the room. Copies what
/// it needs of `room`. Empty when nothing is ever taken away.
std::function<void(sim::World&)> takeAwayDelivered(const TidyRoom& room, double rest_s = 0.5);

}  // namespace cp::pipeline
