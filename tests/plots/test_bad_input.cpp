// Bad input gives a figure that says so, or a clear error, never a crash:
// empty traces, NaN and infinite samples, a broken map, an unwritable folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "core/errors.hpp"
#include "plots/activation_figure.hpp"
#include "plots/compensation_figure.hpp"
#include "plots/signals_figure.hpp"
#include "plots/trajectory_figure.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"
#include "fixtures/synthetic_trace.hpp"

namespace fs = std::filesystem;
using namespace cp::plots;

namespace {
bool nonEmpty(const FigureFiles& f) {
  return fs::exists(f.png) && fs::exists(f.svg) && fs::file_size(f.png) > 0 && fs::file_size(f.svg) > 0;
}
}  // namespace

TEST(PlotsBadInput, EmptyTraceGivesFiguresThatSaySo) {
  const fs::path dir = plots_test::freshDir("bad_empty");
  const std::vector<cp::TelemetryRow> none;
  const cp::OccupancyGrid map{40, 20, 0.05, {}, std::vector<std::uint8_t>(800, 0)};
  const FigureFiles s = writeSignalsFigure(dir / "signals", none, {"push", 0.15});
  const FigureFiles a = writeActivationFigure(dir / "activation", none);
  const FigureFiles t = writeTrajectoryFigure(dir / "trajectory", map, plots_test::sineCorridor(), none, std::nullopt);
  const FigureFiles c = writeCompensationFigure(dir / "compensation", plots_test::sineCorridor(), none, none, 0.15);
  for (const auto& f : {s, a, t, c}) {
    EXPECT_TRUE(nonEmpty(f)) << f.png;
    EXPECT_NE(plots_test::svgAllText(f.svg.string()).find("no samples"), std::string::npos) << f.svg;
  }
  EXPECT_TRUE(nonEmpty(writeTrajectoryPanels(dir / "no_panels", {})));
}

TEST(PlotsBadInput, NanAndInfiniteSamplesBreakTheLinesWithoutCrashing) {
  const fs::path dir = plots_test::freshDir("bad_nan");
  auto trace = plots_test::sineTrace(200);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < trace.size(); i += 3) {
    trace[i].t = cp::kNaN;
    trace[i].robot_x = cp::kNaN;
    trace[i].object_y = inf;
    trace[i].gamma = -inf;
    trace[i].mu_alpha = cp::kNaN;
    trace[i].cmd_vx = cp::kNaN;
    trace[i].target_x = inf;
  }
  trace.front().object_r = cp::kNaN;
  EXPECT_TRUE(nonEmpty(writeSignalsFigure(dir / "signals", trace, {"push", 0.15})));
  EXPECT_TRUE(nonEmpty(writeActivationFigure(dir / "activation", trace)));
  TrajectoryPanel p;
  p.corridor = plots_test::sineCorridor();
  p.trace = trace;
  const FigureFiles t = writeTrajectoryPanels(dir / "trajectory", {p});
  EXPECT_TRUE(nonEmpty(t));
  EXPECT_EQ(plots_test::tickProblems(plots_test::svgTexts(t.svg.string())), "");
}

TEST(PlotsBadInput, AllNanTraceGivesAFigure) {
  std::vector<cp::TelemetryRow> trace(50);  // every value NaN
  const fs::path dir = plots_test::freshDir("bad_all_nan");
  EXPECT_TRUE(nonEmpty(writeSignalsFigure(dir / "signals", trace)));
  EXPECT_TRUE(nonEmpty(writeActivationFigure(dir / "activation", trace)));
  EXPECT_TRUE(activationSnapshots(trace).empty());
}

TEST(PlotsBadInput, MapWhoseCellsDoNotMatchItsSizeIsLeftOut) {
  const cp::OccupancyGrid broken{100, 100, 0.05, {}, std::vector<std::uint8_t>(10, 1)};
  const auto trace = plots_test::sineTrace(50);
  EXPECT_TRUE(nonEmpty(
      writeTrajectoryFigure(plots_test::freshDir("bad_map") / "trajectory", broken, plots_test::sineCorridor(), trace, std::nullopt)));
}

TEST(PlotsBadInput, UnwritableFolderIsAnInputErrorNamingTheFile) {
  const fs::path missing = plots_test::freshDir("bad_unwritable") / "no_such_folder" / "signals";
  try {
    writeSignalsFigure(missing, plots_test::sineTrace(10));
    FAIL() << "expected InputError";
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder/signals.png"), std::string::npos) << e.what();
  }
}
