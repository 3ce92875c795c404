#pragma once
// What every push of a tidy run shares: the scene (robot, controller,
// planner, corridor), the room, the options, the output folder, the world
// it tidies and how it is sensed, the books, the room's console (if any)
// and the number of pushes so far.
#include <filesystem>

#include "pipeline/console.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tidy_book.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_sensing.hpp"
#include "pipeline/tidy_session.hpp"
#include "pipeline/tidy_world.hpp"

namespace cp::pipeline {

struct TidyContext {
  const Scene& scene;
  const TidyRoom& room;
  const TidyOptions& opts;
  std::filesystem::path out;
  TidyWorld& world;
  TidySensing& sensing;
  TidyBook& book;
  Console* console = nullptr;  ///< with --ui: one for the whole room
  int pushes = 0;
};

}  // namespace cp::pipeline
