// room.png of a tidy run: every object numbered by its delivery order at
// where it ended, an undelivered one marked with a cross, the title once
// at the top of the page, and the legend naming what is drawn. Checked on
// the SVG's text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "plots/room_figure.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"

using namespace cp::plots;
using cp::Vec2;

namespace {

cp::OccupancyGrid walledRoom() {
  cp::OccupancyGrid g;
  g.width = 200;
  g.height = 100;
  g.resolution = 0.05;
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int x = 0; x < g.width; ++x)
    for (int y = 0; y < g.height; ++y)
      if (x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1) g.cells[static_cast<std::size_t>(y) * g.width + x] = 1;
  return g;
}

RoomFigure threeBoxes(const cp::OccupancyGrid& map) {
  RoomFigure f;
  f.title = "box-delivery: 2 of 3 delivered";
  f.map = &map;
  f.receptacle = {{8.5, 3.5}, {10.0, 3.5}, {10.0, 5.0}, {8.5, 5.0}};
  const double nan = std::nan("");
  f.robot_track = {{1.0, 1.0}, {2.0, 1.2}, {nan, nan}, {5.0, 2.0}, {6.0, 3.0}};
  f.objects.push_back({"box_a", 0.3, {2.0, 1.5}, {9.2, 4.2}, {{2.0, 1.5}, {5.0, 3.0}, {9.2, 4.2}}, 1});
  f.objects.push_back({"box_b", 0.3, {4.0, 4.0}, {9.4, 4.4}, {{4.0, 4.0}, {9.4, 4.4}}, 0});
  f.objects.push_back({"box_c", 0.3, {7.0, 1.0}, {7.3, 1.2}, {{7.0, 1.0}, {7.3, 1.2}}, -1});
  return f;
}

int countText(const std::vector<plots_test::SvgText>& texts, const std::string& s) {
  return static_cast<int>(std::count_if(texts.begin(), texts.end(), [&](const auto& t) {
    return t.text == s || t.text == " " + s;
  }));
}

}  // namespace

TEST(RoomFigure, NumbersEachDeliveredObjectByItsOrderAndCrossesTheOthers) {
  const auto dir = plots_test::freshDir("room_figure");
  const cp::OccupancyGrid map = walledRoom();
  const FigureFiles files = writeRoomFigure(dir / "room", threeBoxes(map));
  ASSERT_TRUE(std::filesystem::exists(files.png));
  ASSERT_TRUE(std::filesystem::exists(files.svg));
  const auto texts = plots_test::svgTexts(files.svg.string());
  // box_b was delivered first, box_a second: labels "(1)" and "(2)", each once
  // beside its end disc (box_b's end lies right of and above box_a's).
  ASSERT_EQ(countText(texts, "(1)"), 1) << plots_test::svgAllText(files.svg.string());
  ASSERT_EQ(countText(texts, "(2)"), 1);
  const auto at = [&](const std::string& s) {
    return *std::find_if(texts.begin(), texts.end(), [&](const auto& t) { return t.text == s || t.text == " " + s; });
  };
  EXPECT_GT(at("(1)").x, at("(2)").x);
  EXPECT_GT(at("(1)").y, at("(2)").y);  // PLplot's svg keeps y up
  EXPECT_EQ(countText(texts, "(3)"), 0) << "the undelivered object gets no number";
  EXPECT_EQ(countText(texts, "box-delivery: 2 of 3 delivered"), 1);
  const std::string all = plots_test::svgAllText(files.svg.string());
  for (const char* legend : {"robot", "receptacle", "delivered: (k) its order", "not delivered", "start"})
    EXPECT_NE(all.find(legend), std::string::npos) << legend << " missing from\n" << all;
}

TEST(RoomFigure, ARoomWithoutReceptacleOrUndeliveredObjectsLeavesThemOutOfTheLegend) {
  const auto dir = plots_test::freshDir("room_figure_plain");
  const cp::OccupancyGrid map = walledRoom();
  RoomFigure f = threeBoxes(map);
  f.receptacle.clear();
  f.objects.pop_back();
  const FigureFiles files = writeRoomFigure(dir / "room", f);
  const std::string all = plots_test::svgAllText(files.svg.string());
  EXPECT_EQ(all.find("receptacle"), std::string::npos) << all;
  EXPECT_EQ(all.find("not delivered"), std::string::npos) << all;
  EXPECT_NE(all.find("delivered: (k) its order"), std::string::npos) << all;
}
