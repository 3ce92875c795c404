// Occupancy map -> few static rectangles, exactly covering the blocked cells.
#include <gtest/gtest.h>

#include "sim/obstacle_rects.hpp"
#include "sim/random.hpp"

using namespace cp;
using namespace cp::sim;

namespace {
OccupancyGrid emptyGrid(int w, int h) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution = 0.05;
  g.cells.assign(static_cast<std::size_t>(w) * h, 0);
  return g;
}
void fill(OccupancyGrid& g, int x0, int y0, int x1, int y1, std::uint8_t v = 1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) g.cells[static_cast<std::size_t>(y) * g.width + x] = v;
}
}  // namespace

TEST(ObstacleRects, CoverEveryBlockedCellExactlyOnce) {
  OccupancyGrid g = emptyGrid(60, 40);
  Rng rng(7);
  for (auto& c : g.cells) c = rng.uniform() < 0.3 ? (rng.uniform() < 0.2 ? 255 : 1) : 0;
  std::vector<int> cover(g.cells.size(), 0);
  for (const CellRect& r : mergeBlockedCells(g))
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) ++cover[static_cast<std::size_t>(y) * g.width + x];
  for (std::size_t i = 0; i < cover.size(); ++i) ASSERT_EQ(cover[i], g.cells[i] != 0 ? 1 : 0) << "cell " << i;
}

TEST(ObstacleRects, RoomOfFortyMetresNeedsFewRectangles) {
  // 40 x 40 m at 5 cm: walls 20 cm thick, a few tables and shelves.
  OccupancyGrid g = emptyGrid(800, 800);
  fill(g, 0, 0, 800, 4);
  fill(g, 0, 796, 800, 800);
  fill(g, 0, 0, 4, 800);
  fill(g, 796, 0, 800, 800);
  fill(g, 100, 100, 140, 300);
  fill(g, 400, 200, 600, 240);
  fill(g, 300, 500, 320, 700);
  const auto rects = mergeBlockedCells(g);
  int cells = 0;
  for (const auto& r : rects) cells += r.cellCount();
  std::cout << "rectangles: " << rects.size() << " for " << cells << " blocked cells\n";
  EXPECT_LE(rects.size(), 12u);
  int blocked = 0;
  for (auto c : g.cells) blocked += c != 0;
  EXPECT_EQ(cells, blocked);
}
