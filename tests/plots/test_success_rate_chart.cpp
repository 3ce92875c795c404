// The Table I bar chart: one bar per (path, width), its rate written on it,
// the paper's rates as markers, widths as the categories.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.hpp"
#include "plots/success_rate_chart.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"

namespace fs = std::filesystem;
using namespace cp::plots;

namespace {
SuccessTable table() {
  SuccessTable t;
  t.controller = "ours";
  for (const std::string path : {"straight", "sine"})
    for (double w : {1.4, 1.8, 1.6}) {
      SuccessCell c;
      c.path = path;
      c.width = w;
      c.trials = 5;
      c.successes = path == "straight" ? 5 : (w > 1.7 ? 4 : 3);
      c.reference_percent = path == "straight" ? 90.0 : 80.0;
      t.cells.push_back(c);
    }
  return t;
}
}  // namespace

TEST(SuccessRateChart, BarsPerPathAndWidthWithRatesReferenceAndUnits) {
  const FigureFiles f = writeSuccessRateChart(plots_test::freshDir("chart_ok") / "table1_ours", table());
  ASSERT_TRUE(fs::exists(f.png));
  EXPECT_GT(fs::file_size(f.png), 2000u);
  const std::string text = plots_test::svgAllText(f.svg.string());
  for (const std::string needle :
       {"ours: success rate, 5 trials per cell", "corridor width w [m]", "success rate [%]", "straight path",
        "sine path", "paper (real robot)", "100%", "80%", "60%", "1.8", "1.6", "1.4"})
    EXPECT_NE(text.find(needle), std::string::npos) << needle << " missing in\n" << text;
  EXPECT_EQ(plots_test::tickProblems(plots_test::svgTexts(f.svg.string())), "");
  // Wide to narrow, as in Table I: 1.8 is left of 1.4.
  double x18 = -1, x14 = -1;
  for (const auto& t : plots_test::svgTexts(f.svg.string())) {
    if (t.text == "1.8") x18 = t.x;
    if (t.text == "1.4") x14 = t.x;
  }
  EXPECT_LT(x18, x14);
}

TEST(SuccessRateChart, MoreSuccessesThanTrialsIsAnInputError) {
  SuccessTable t = table();
  t.cells[2].successes = 6;
  EXPECT_THROW(writeSuccessRateChart(plots_test::freshDir("chart_bad") / "table1", t), cp::InputError);
}

TEST(SuccessRateChart, EmptyTableStillGivesAFigure) {
  SuccessTable t;
  t.controller = "paper";
  const FigureFiles f = writeSuccessRateChart(plots_test::freshDir("chart_empty") / "table1_paper", t);
  EXPECT_TRUE(fs::exists(f.svg));
  EXPECT_NE(plots_test::svgAllText(f.svg.string()).find("no trials"), std::string::npos);
}
