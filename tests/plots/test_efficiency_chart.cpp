// The efficiency figure (plots/efficiency_chart.hpp): per cell (path,
// width) one bar per controller, time / (L / V_max) above, robot path / object path below,
// each bar's median written on it, the ideal 1 and the 1.3 target as lines.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.hpp"
#include "plots/efficiency_chart.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"

namespace fs = std::filesystem;
using namespace cp::plots;

namespace {
EfficiencyTable table() {
  EfficiencyTable t;
  for (const std::string controller : {"ours", "authors"})
    for (const std::string path : {"straight", "sine"})
      for (double w : {1.4, 1.8}) {
        EfficiencyCell c;
        c.controller = controller;
        c.path = path;
        c.width = w;
        c.delivered = 5;
        c.time_ratio = controller == "ours" ? 1.21 : 2.87;
        c.path_ratio = controller == "ours" ? 1.09 : 1.44;
        t.cells.push_back(c);
      }
  t.cells.back().delivered = 0;  // authors, sine 1.8: nothing delivered, no bar
  t.cells.back().time_ratio = t.cells.back().path_ratio = cp::kNaN;
  return t;
}
}  // namespace

TEST(EfficiencyChart, OneBarPerControllerAndCellWithMediansIdealAndTarget) {
  const FigureFiles f = writeEfficiencyChart(plots_test::freshDir("efficiency_ok") / "efficiency", table());
  ASSERT_TRUE(fs::exists(f.png));
  EXPECT_GT(fs::file_size(f.png), 2000u);
  const std::string text = plots_test::svgAllText(f.svg.string());
  for (const std::string needle : {"efficiency of the delivered trials", "robot path / object path",
                                   "path, corridor width w [m]", "ours", "authors", "ideal (1)", "target (1.3)",
                                   "1.21", "2.87", "1.09", "1.44", "straight 1.8", "sine 1.4"})
    EXPECT_NE(text.find(needle), std::string::npos) << needle << " missing in\n" << text;
  EXPECT_EQ(plots_test::tickProblems(plots_test::svgTexts(f.svg.string())), "");
  // Paths in order of first appearance, wide to narrow within a path, as in Table I.
  double straight18 = -1, straight14 = -1, sine18 = -1;
  int undelivered = 0;
  for (const auto& t : plots_test::svgTexts(f.svg.string())) {
    if (t.text == "straight 1.8") straight18 = t.x;
    if (t.text == "straight 1.4") straight14 = t.x;
    if (t.text == "sine 1.8") sine18 = t.x;
    if (t.text == "-") ++undelivered;
  }
  EXPECT_LT(straight18, straight14);
  EXPECT_LT(straight14, sine18);
  EXPECT_EQ(undelivered, 2) << "the undelivered cell is marked in both panels";
}

TEST(EfficiencyChart, ADeliveredCellWithoutARatioIsAnInputError) {
  EfficiencyTable t = table();
  t.cells[1].path_ratio = cp::kNaN;
  EXPECT_THROW(writeEfficiencyChart(plots_test::freshDir("efficiency_bad") / "efficiency", t), cp::InputError);
  t = table();
  t.cells[0].delivered = -1;
  EXPECT_THROW(writeEfficiencyChart(plots_test::freshDir("efficiency_bad2") / "efficiency", t), cp::InputError);
}

TEST(EfficiencyChart, EmptyTableStillGivesAFigure) {
  const FigureFiles f = writeEfficiencyChart(plots_test::freshDir("efficiency_empty") / "efficiency", {});
  EXPECT_TRUE(fs::exists(f.svg));
  EXPECT_NE(plots_test::svgAllText(f.svg.string()).find("no trials"), std::string::npos);
}
