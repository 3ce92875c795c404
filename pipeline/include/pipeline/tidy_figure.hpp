#pragma once
// room.png (and .svg) of a tidy run (plots/room_figure.hpp): the room, the
// receptacle, the robot's and every object's track, numbered by the order
// they were delivered in.
#include <filesystem>

#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_session.hpp"

namespace cp::pipeline {

void writeTidyFigure(const TidyResult& result, const TidyRoom& room, const std::filesystem::path& dir);

}  // namespace cp::pipeline
