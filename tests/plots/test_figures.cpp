// Every figure function writes a PNG and an SVG; the SVG (text stays text
// with PLplot's svg device) carries the axis titles with units, the legend
// entries and tick labels on 1-2-5 steps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "plots/activation_figure.hpp"
#include "plots/compensation_figure.hpp"
#include "plots/signals_figure.hpp"
#include "plots/trajectory_figure.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"
#include "fixtures/synthetic_trace.hpp"

namespace fs = std::filesystem;
using namespace cp::plots;
using plots_test::svgAllText;
using plots_test::svgTexts;
using plots_test::tickProblems;

namespace {

// A PNG starts with its signature; an SVG with XML and an <svg> element.
void expectBothFiles(const FigureFiles& f) {
  ASSERT_TRUE(fs::exists(f.png)) << f.png;
  ASSERT_TRUE(fs::exists(f.svg)) << f.svg;
  EXPECT_GT(fs::file_size(f.png), 2000u);
  EXPECT_GT(fs::file_size(f.svg), 2000u);
  std::ifstream png(f.png, std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::ifstream svg(f.svg);
  std::string all((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("<svg"), std::string::npos);
  EXPECT_NE(all.find("</svg>"), std::string::npos);
}

void expectContains(const std::string& text, const std::vector<std::string>& needles) {
  for (const auto& n : needles) EXPECT_NE(text.find(n), std::string::npos) << "missing \"" << n << "\" in\n" << text;
}

cp::OccupancyGrid roomMap() {
  cp::OccupancyGrid g;
  g.width = 160;
  g.height = 80;
  g.resolution = 0.05;
  g.origin = cp::Pose2{-0.8, -2.0, 0.0};
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int x = 0; x < g.width; ++x)
    for (int y = 0; y < g.height; ++y) {
      const bool wall = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      const bool box = x >= 70 && x < 80 && y >= 60;  // an obstacle above the sine's crest
      const bool unknown = x >= 140 && y < 10;
      if (wall || box) g.cells[static_cast<std::size_t>(y) * g.width + x] = 1;
      else if (unknown) g.cells[static_cast<std::size_t>(y) * g.width + x] = 255;
    }
  return g;
}

}  // namespace

TEST(SignalsFigure, WritesSpeedGammaAndActivationWithUnitsAndLegend) {
  const auto trace = plots_test::sineTrace();
  const FigureFiles f = writeSignalsFigure(plots_test::freshDir("test_signals") / "signals", trace, {"push", 0.15});
  expectBothFiles(f);
  expectContains(svgAllText(f.svg.string()),
                 {"t [s]", "speed [m/s]", "angle [rad]", "ψpush [-]", "|u| commanded", "V (Eq. 7)", "γ", "μγ",
                  "commanded speed", "object movement error", "push activation"});
  EXPECT_EQ(tickProblems(svgTexts(f.svg.string())), "");
}

TEST(SignalsFigure, LeavesOutTheSpeedOfEq7WithoutVmax) {
  const auto trace = plots_test::sineTrace(100);
  const FigureFiles f = writeSignalsFigure(plots_test::freshDir("test_signals_novmax") / "signals", trace);
  EXPECT_EQ(svgAllText(f.svg.string()).find("Eq. 7"), std::string::npos);
}

TEST(ActivationFigure, FourCurvesAtIncreasingTimesOverAlphaInMultiplesOfPi) {
  const auto trace = plots_test::sineTrace();
  const auto picks = activationSnapshots(trace);
  ASSERT_EQ(picks.size(), 4u);
  EXPECT_EQ(picks.front(), 0u);
  EXPECT_EQ(picks.back(), trace.size() - 1);
  for (std::size_t k = 1; k < picks.size(); ++k) EXPECT_LT(trace[picks[k - 1]].t, trace[picks[k]].t);

  const FigureFiles f = writeActivationFigure(plots_test::freshDir("test_activation") / "activation", trace);
  expectBothFiles(f);
  const std::string text = svgAllText(f.svg.string());
  expectContains(text, {"α [rad]", "ψpush(α) [-]", "t1 = 0.0 s", "t2 =", "t3 =", "t4 = 20.0 s", "μα", "σα",
                        "π/2", "3π/2", "2π"});
  EXPECT_EQ(tickProblems(svgTexts(f.svg.string())), "");
}

TEST(ActivationFigure, SnapshotsSkipRowsWithoutAdaptationState) {
  auto trace = plots_test::sineTrace(10);
  for (std::size_t i = 0; i < 6; ++i) trace[i].sigma_alpha = cp::kNaN;
  const auto picks = activationSnapshots(trace);
  ASSERT_EQ(picks.size(), 4u);
  EXPECT_EQ(picks.front(), 6u);
  EXPECT_EQ(picks.back(), 9u);
  EXPECT_EQ(activationSnapshots(trace, 2), (std::vector<std::size_t>{6, 9}));
}

TEST(ActivationFigure, SnapshotsEndAtTheLastChangeOfTheAdaptation) {
  auto trace = plots_test::sineTrace(100);
  for (std::size_t i = 60; i < trace.size(); ++i) {  // the push ended: mu and sigma frozen
    trace[i].mu_alpha = trace[59].mu_alpha;
    trace[i].sigma_alpha = trace[59].sigma_alpha;
  }
  const auto picks = activationSnapshots(trace);
  ASSERT_EQ(picks.size(), 4u);
  EXPECT_EQ(picks.front(), 0u);
  EXPECT_EQ(picks.back(), 59u);
}

TEST(TrajectoryFigure, MapCorridorTrajectoriesTargetsAndGoalWithMetreAxes) {
  const auto trace = plots_test::sineTrace();
  const cp::OccupancyGrid map = roomMap();
  const FigureFiles f = writeTrajectoryFigure(plots_test::freshDir("test_trajectory") / "trajectory", map, plots_test::sineCorridor(),
                                              trace, cp::Vec2(2 * M_PI, 0.0), "sine, w = 1.6 m");
  expectBothFiles(f);
  expectContains(svgAllText(f.svg.string()),
                 {"x [m]", "y [m]", "sine, w = 1.6 m", "corridor", "path", "target points", "robot", "object",
                  "goal"});
  EXPECT_EQ(tickProblems(svgTexts(f.svg.string())), "");
}

TEST(TrajectoryFigure, WideAndNarrowCorridorSideBySideWithoutAMap) {
  const auto trace = plots_test::sineTrace(300);
  TrajectoryPanel wide, narrow;
  wide.title = "w = 3.4 m";
  wide.corridor = plots_test::sineCorridor(3.4);
  wide.trace = trace;
  narrow.title = "w = 1.0 m, #gz = 0.862";
  narrow.corridor = plots_test::sineCorridor(1.0);
  narrow.trace = trace;
  const FigureFiles f = writeTrajectoryPanels(plots_test::freshDir("test_fig8") / "fig8", {wide, narrow});
  expectBothFiles(f);
  expectContains(svgAllText(f.svg.string()), {"w = 3.4 m", "w = 1.0 m, ζ = 0.862", "x [m]", "y [m]"});
  EXPECT_EQ(tickProblems(svgTexts(f.svg.string())), "");
}

TEST(PlanFigure, MapCorridorStartAndGoal) {
  const FigureFiles f = writePlanFigure(plots_test::freshDir("test_plan") / "plan.png", roomMap(), plots_test::sineCorridor(),
                                        cp::Vec2(0, 0), cp::Vec2(2 * M_PI, 0));
  EXPECT_EQ(f.png.filename(), "plan.png");  // a stem given with .png keeps one extension
  EXPECT_EQ(f.svg.filename(), "plan.svg");
  expectBothFiles(f);
  expectContains(svgAllText(f.svg.string()), {"plan: ", "corridor w = 1.60 m", "object start", "goal", "x [m]"});
}

TEST(CompensationFigure, BothTrajectoriesGammaAndSpeedOfEq7) {
  const auto with = plots_test::sineTrace(400);
  auto without = plots_test::sineTrace(500);
  for (auto& r : without) r.gamma *= 3.0;
  const FigureFiles f =
      writeCompensationFigure(plots_test::freshDir("test_fig9") / "compensation", plots_test::sineCorridor(), with, without, 0.15);
  expectBothFiles(f);
  expectContains(svgAllText(f.svg.string()),
                 {"with compensation (Eq. 6)", "without compensation", "γ [rad]", "speed [m/s]", "t [s]",
                  "γ with", "γ without", "|u| with", "V with (Eq. 7)", "x [m]"});
  EXPECT_EQ(tickProblems(svgTexts(f.svg.string())), "");
}

TEST(TickCheck, RecognisesNiceAndBadSteps) {
  EXPECT_TRUE(plots_test::isNiceStep(0.05));
  EXPECT_TRUE(plots_test::isNiceStep(20));
  EXPECT_TRUE(plots_test::isNiceStep(0.25));
  EXPECT_FALSE(plots_test::isNiceStep(0.0075));
  EXPECT_FALSE(plots_test::isNiceStep(29));
  using plots_test::SvgText;
  EXPECT_NE(tickProblems({{"middle", 10, 5, false, "0"}, {"middle", 20, 5, false, "29"}, {"middle", 30, 5, false, "58"}}),
            "");
  EXPECT_EQ(tickProblems({{"middle", 10, 5, false, "0.00"}, {"middle", 20, 5, false, "0.05"},
                          {"middle", 30, 5, false, "0.10"}}),
            "");
}
