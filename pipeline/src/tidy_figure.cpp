#include "pipeline/tidy_figure.hpp"

#include <fmt/format.h>

#include "plots/room_figure.hpp"

namespace cp::pipeline {

void writeTidyFigure(const TidyResult& result, const TidyRoom& room, const std::filesystem::path& dir) {
  plots::RoomFigure f;
  f.title = fmt::format("{}: {} of {} delivered in {:.0f} s, robot path {:.1f} m",
                        std::filesystem::path(room.map_name).filename().string(), result.delivered,
                        result.objects.size(), result.time_s, result.robot_path_m);
  f.map = &room.map;
  if (room.receptacle) f.receptacle = room.receptacle->polygon;
  f.robot_track = result.robot_track;
  for (std::size_t i = 0; i < result.objects.size() && i < room.objects.size(); ++i) {
    const ObjectOutcome& o = result.objects[i];
    plots::RoomFigureObject fo;
    fo.name = o.name;
    fo.radius = room.objects[i].radius();
    fo.start = room.objects[i].start.position();
    fo.end = o.final_position;
    fo.track = o.track;
    fo.order = o.delivered ? o.order : -1;
    f.objects.push_back(std::move(fo));
  }
  plots::writeRoomFigure(dir / "room", f);
}

}  // namespace cp::pipeline
