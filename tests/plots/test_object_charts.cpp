// The figures of success against object properties: the heat map over two
// binned properties and the binned rate chart, each file written with its
// titles, cells and counts as text; shapes that do not fit refused.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.hpp"
#include "plots/binned_rate_chart.hpp"
#include "plots/heat_map.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"

namespace fs = std::filesystem;
using namespace cp::plots;

namespace {
HeatMap heatMap() {
  HeatMap m;
  m.title = "ours: success over the rolling axis";
  m.x_label = "rolling axis angle [deg]";
  m.y_label = "friction ratio";
  m.x_edges = {0, 60, 120, 180};
  m.y_edges = {0.05, 0.3, 1.0};
  m.trials = {4, 0, 2, 1, 3, 5};
  m.successes = {3, 0, 1, 1, 0, 5};
  return m;
}

BinnedRates binned() {
  BinnedRates c;
  c.title = "success rate against the object's mass";
  c.x_label = "mass [kg]";
  c.bin_labels = {"0.1-1", "1-8"};
  c.series = {"ours", "oracle"};
  c.trials = {{4, 6}, {4, 6}};
  c.successes = {{2, 6}, {4, 3}};
  return c;
}
}  // namespace

TEST(HeatMap, WritesEveryCellWithItsRateAndTrials) {
  const FigureFiles f = writeHeatMap(plots_test::freshDir("heat_ok") / "anisotropy_ours", heatMap());
  ASSERT_TRUE(fs::exists(f.png));
  EXPECT_GT(fs::file_size(f.png), 2000u);
  const std::string text = plots_test::svgAllText(f.svg.string());
  for (const std::string needle : {"ours: success over the rolling axis", "rolling axis angle [deg]", "friction ratio",
                                   "75% (4)", "50% (2)", "100% (1)", "0% (3)", "100% (5)", "120", "0.3"})
    EXPECT_NE(text.find(needle), std::string::npos) << needle << " in\n" << text;
}

TEST(HeatMap, RefusesCountsThatDoNotFitTheBins) {
  const fs::path dir = plots_test::freshDir("heat_bad");
  HeatMap m = heatMap();
  m.trials.pop_back();
  EXPECT_THROW(writeHeatMap(dir / "a", m), cp::InputError);
  m = heatMap();
  m.successes[0] = 5;  // of 4 trials
  EXPECT_THROW(writeHeatMap(dir / "b", m), cp::InputError);
  m = heatMap();
  m.x_edges = {0, 60, 60, 180};
  EXPECT_THROW(writeHeatMap(dir / "c", m), cp::InputError);
}

TEST(BinnedRateChart, WritesABarPerSeriesAndBinWithTheCounts) {
  const FigureFiles f = writeBinnedRateChart(plots_test::freshDir("binned_ok") / "success_vs_mass", binned());
  ASSERT_TRUE(fs::exists(f.png));
  EXPECT_GT(fs::file_size(f.png), 2000u);
  const std::string text = plots_test::svgAllText(f.svg.string());
  for (const std::string needle : {"success rate against the object's mass", "mass [kg]", "success rate [%]",
                                   "0.1-1", "1-8", "ours", "oracle", "n = 4", "n = 6", "50", "100"})
    EXPECT_NE(text.find(needle), std::string::npos) << needle << " in\n" << text;
}

TEST(BinnedRateChart, RefusesCountsOfTheWrongShape) {
  const fs::path dir = plots_test::freshDir("binned_bad");
  BinnedRates c = binned();
  c.trials[1].pop_back();
  EXPECT_THROW(writeBinnedRateChart(dir / "a", c), cp::InputError);
  c = binned();
  c.successes[0][0] = -1;
  EXPECT_THROW(writeBinnedRateChart(dir / "b", c), cp::InputError);
}
