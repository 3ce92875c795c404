// learned_response.png: the learned axis against the true one over time.
// The angle helpers are checked on lines seen from either end (an axis at
// 89 deg and one at -89 deg are 2 deg apart, not 178).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "plots/learned_response_figure.hpp"
#include "svg_text.hpp"
#include "test_dirs.hpp"

using namespace cp::plots;
using plots_test::svgAllText;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A cart turning from 0 to 60 deg while its learned axis (object frame)
// settles from 30 deg off onto the true 45 deg; nothing learned in the
// first second.
std::vector<cp::TelemetryRow> settlingTrace(int n = 200) {
  std::vector<cp::TelemetryRow> trace(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    cp::TelemetryRow& r = trace[static_cast<std::size_t>(i)];
    r.t = 10.0 + 0.1 * i;
    r.object_yaw = 60.0 * kDeg * i / n;
    if (i < 10) continue;
    r.learned_axis = (45.0 + 30.0 * std::exp(-0.05 * (i - 10))) * kDeg;
    r.learned_consistency = 1.0 - 0.5 * std::exp(-0.1 * (i - 10));
    r.learned_rail = r.learned_consistency >= 0.9 ? 1.0 : 0.0;
  }
  return trace;
}

}  // namespace

TEST(LearnedResponseFigure, AxisAnglesAreLinesWithinPlusMinusNinetyDegrees) {
  EXPECT_NEAR(axisDegrees(100.0 * kDeg), -80.0, 1e-9);
  EXPECT_NEAR(axisDegrees(-90.0 * kDeg), 90.0, 1e-9);
  EXPECT_NEAR(axisDegrees(200.0 * kDeg), 20.0, 1e-9);
  EXPECT_TRUE(std::isnan(axisDegrees(cp::kNaN)));
}

TEST(LearnedResponseFigure, TheErrorIsTheAngleBetweenTheTwoLines) {
  std::vector<cp::TelemetryRow> trace(3);
  trace[0].learned_axis = 46.0 * kDeg;   // 1 deg past the true 45
  trace[1].learned_axis = -86.0 * kDeg;  // the line at 94 deg: 49 deg past 45, not -131
  const std::vector<double> e = learnedAxisErrorDegrees(trace, 45.0 * kDeg);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NEAR(e[0], 1.0, 1e-9);
  EXPECT_NEAR(e[1], 49.0, 1e-9);
  EXPECT_TRUE(std::isnan(e[2]));  // nothing learned on that row
  // In the world frame: the object's yaw plus the learned axis.
  trace[0].object_yaw = 50.0 * kDeg;
  const std::vector<double> w = learnedWorldAxisDegrees(trace);
  EXPECT_NEAR(w[0], -84.0, 1e-9);  // 96 deg is the line at -84
  EXPECT_TRUE(std::isnan(w[1]));   // no yaw measured
}

TEST(LearnedResponseFigure, WritesTheLearnedAndTrueAxesTheErrorAndTheVerdict) {
  const auto trace = settlingTrace();
  LearnedResponseOptions o;
  o.title = "ours, sine, w = 1.4 m: what it learned of cart";
  o.true_axis_body = 45.0 * kDeg;
  const FigureFiles f = writeLearnedResponseFigure(plots_test::freshDir("test_learned") / "learned_response", trace, o);
  ASSERT_TRUE(std::filesystem::exists(f.png));
  ASSERT_TRUE(std::filesystem::exists(f.svg));
  const std::string svg = svgAllText(f.svg.string());
  for (const char* text : {"rolling axis, world frame", "axis [deg]", "learned", "true", "learned - true",
                           "error [deg]", "consistency", "rail (1) or not (0)", "t [s]", "what it learned of cart"})
    EXPECT_NE(svg.find(text), std::string::npos) << "missing " << text;
}

TEST(LearnedResponseFigure, WithoutTheTruthOnlyTheLearnedAxisIsDrawn) {
  const auto trace = settlingTrace(50);
  const FigureFiles f = writeLearnedResponseFigure(plots_test::freshDir("test_learned_live") / "learned", trace);
  const std::string svg = svgAllText(f.svg.string());
  EXPECT_EQ(svg.find("learned - true"), std::string::npos);
  EXPECT_NE(svg.find("no samples"), std::string::npos);  // the error panel says so
}
