#include "pipeline/tidy_take_away.hpp"

#include <algorithm>
#include <memory>
#include <vector>

namespace cp::pipeline {

bool boundForReceptacle(const TidyRoom& room, int i) {
  return room.receptacle && !room.objects.at(static_cast<std::size_t>(i)).goal;
}

bool insideReceptacle(const TidyRoom& room, int i, const Vec2& centre) {
  return boundForReceptacle(room, i) && room.receptacle->contains(centre);
}

bool takenAwayWhenDelivered(const TidyRoom& room, int i) {
  return boundForReceptacle(room, i) && room.receptacle->takes_away;
}

std::function<void(sim::World&)> takeAwayDelivered(const TidyRoom& room, double rest_s) {
  TidyRoom rule;  // the rule's part of the room: the receptacle and who goes there
  rule.receptacle = room.receptacle;
  rule.objects = room.objects;
  bool any = false;
  for (std::size_t i = 0; i < room.objects.size(); ++i) any = any || takenAwayWhenDelivered(room, static_cast<int>(i));
  if (!any) return {};
  struct Rest {
    bool inside = false;          // it lay inside at the last step
    Vec2 anchor = Vec2::Zero();   // where it lay when it last moved by 1 cm
    double since = 0.0;           // s, the world's time then
  };
  auto rests = std::make_shared<std::vector<Rest>>(room.objects.size());
  return [rule = std::move(rule), rests, rest_s](sim::World& world) {
    const int n = std::min(world.objectCount(), static_cast<int>(rests->size()));
    for (int i = 0; i < n; ++i) {
      if (world.objectRemoved(i) || !takenAwayWhenDelivered(rule, i)) continue;
      Rest& r = (*rests)[static_cast<std::size_t>(i)];
      const Vec2 c = world.objectCentre(i);
      if (!insideReceptacle(rule, i, c)) {
        r.inside = false;
        continue;
      }
      if (!r.inside || (c - r.anchor).norm() > 0.01) {
        r.inside = true;
        r.anchor = c;
        r.since = world.time();
      } else if (world.time() - r.since >= rest_s) {
        world.removeObject(i);
        // The world's one-object accessors (and the renderer's pushed
        // object, drawn whatever its state) move on to one still in the room.
        if (world.pushedObject() == i)
          for (int j = 0; j < world.objectCount(); ++j)
            if (!world.objectRemoved(j)) {
              world.setPushedObject(j);
              break;
            }
      }
    }
  };
}

}  // namespace cp::pipeline
