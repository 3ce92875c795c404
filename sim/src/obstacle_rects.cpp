#include "sim/obstacle_rects.hpp"

#include <map>
#include <utility>

namespace cp::sim {

std::vector<CellRect> mergeBlockedCells(const OccupancyGrid& grid) {
  std::vector<CellRect> done;
  // Rectangles still growing upwards, keyed by their run [x0, x1).
  std::map<std::pair<int, int>, CellRect> open;
  std::map<std::pair<int, int>, CellRect> next;
  for (int y = 0; y < grid.height; ++y) {
    next.clear();
    int x = 0;
    while (x < grid.width) {
      if (grid.at(x, y) == 0) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < grid.width && grid.at(x, y) != 0) ++x;
      const std::pair<int, int> key{x0, x};
      auto it = open.find(key);
      if (it != open.end()) {
        CellRect r = it->second;
        r.y1 = y + 1;
        next.emplace(key, r);
        open.erase(it);
      } else {
        next.emplace(key, CellRect{x0, y, x, y + 1});
      }
    }
    for (auto& [key, r] : open) done.push_back(r);  // runs that did not continue
    std::swap(open, next);
  }
  for (auto& [key, r] : open) done.push_back(r);
  return done;
}

}  // namespace cp::sim
