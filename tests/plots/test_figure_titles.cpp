// Figures that stand alone: each figure's title is drawn once, at the top
// left of the page and inside it, whatever the number of cells (a panel
// title centred on narrow axes ran off the page: the controller's name was
// lost); signals.png's title is the push's, not glued to a panel's; the
// skill's phases are named in its legend; a trajectory figure states the
// sample it draws. Checked on the text the SVG was drawn with.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "plots/efficiency_chart.hpp"
#include "plots/signals_figure.hpp"
#include "plots/success_rate_chart.hpp"
#include "plots/trajectory_figure.hpp"
#include "svg_text.hpp"
#include "fixtures/synthetic_trace.hpp"
#include "test_dirs.hpp"

using namespace cp::plots;
using plots_test::SvgText;

namespace {

double svgWidth(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::smatch m;
  const std::string text = ss.str();
  EXPECT_TRUE(std::regex_search(text, m, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\""))) << file;
  return m.empty() ? 0.0 : std::stod(m[1]);
}

/// The one text that is exactly `title`; fails when there is none or several.
SvgText findTitle(const std::string& svg, const std::string& title) {
  SvgText found;
  int n = 0;
  for (const SvgText& t : plots_test::svgTexts(svg))
    if (t.text == title || t.text == " " + title) found = t, ++n;
  EXPECT_EQ(n, 1) << "title '" << title << "' drawn " << n << " times in\n" << plots_test::svgAllText(svg);
  return found;
}

/// Starts inside the page and, at a glyph width of at least 0.45 of the
/// 11 px character height, ends inside it too.
void expectInsidePage(const std::string& svg, const std::string& title) {
  const SvgText t = findTitle(svg, title);
  const double width = svgWidth(svg);
  EXPECT_EQ(t.anchor, "start") << title;
  EXPECT_GE(t.x, 0.0) << title;
  EXPECT_LE(t.x + 0.45 * 11.0 * static_cast<double>(title.size()), width)
      << "'" << title << "' at x " << t.x << " cannot fit a page " << width << " px wide";
}

}  // namespace

TEST(FigureTitles, ASuccessChartOfOneCellKeepsTheControllersNameInsideThePage) {
  SuccessTable table;
  table.controller = "no_compensation";
  table.cells.push_back({"straight", 1.4, 22, 17, cp::kNaN});
  const FigureFiles f = writeSuccessRateChart(plots_test::freshDir("titles_one_cell") / "table1", table);
  expectInsidePage(f.svg.string(), "no_compensation: success rate, 22 trials per cell (Table I protocol)");
  // The one group sits in the middle of the axes, not stretched over the page.
  double label_x = -1;
  for (const SvgText& t : plots_test::svgTexts(f.svg.string()))
    if (t.text == "1.4") label_x = t.x;
  const double width = svgWidth(f.svg.string());
  EXPECT_GT(label_x, 0.25 * width);
  EXPECT_LT(label_x, 0.75 * width);
}

TEST(FigureTitles, EfficiencyTitleIsWholeAndItsLegendRightOfTheAxes) {
  EfficiencyTable table;
  table.title = "efficiency of the delivered trials (medians, V#dmax#u = 0.15 m/s)";
  EfficiencyCell c;
  c.controller = "no_adaptation";
  c.path = "sine";
  c.width = 1.4;
  c.delivered = 3;
  c.time_ratio = 1.4;
  c.path_ratio = 1.2;
  table.cells.push_back(c);
  const FigureFiles f = writeEfficiencyChart(plots_test::freshDir("titles_efficiency") / "efficiency", table);
  const std::string svg = f.svg.string();
  // PLplot writes V_max's subscript as its own span: the title's text joins them.
  expectInsidePage(svg, "efficiency of the delivered trials (medians, Vmax = 0.15 m/s)");
  // Every legend entry starts right of every tick label and bar value (the panel).
  double panel_right = 0.0, legend_left = 1e9;
  for (const SvgText& t : plots_test::svgTexts(svg)) {
    if (t.text == "no_adaptation" || t.text == "ideal (1)" || t.text.rfind("target", 0) == 0)
      legend_left = std::min(legend_left, t.x);
    else if (t.text == "sine 1.4" || t.text == "1.40" || t.text == "1.20")
      panel_right = std::max(panel_right, t.x);
  }
  EXPECT_GT(legend_left, panel_right);
}

TEST(FigureTitles, SignalsTitleIsThePushsAndThePhasesAreInTheLegend) {
  const auto trace = plots_test::sineTrace();
  SignalsOptions o;
  o.title = "push done (delivered)";
  const FigureFiles f = writeSignalsFigure(plots_test::freshDir("titles_signals") / "signals", trace, o);
  const std::string svg = f.svg.string();
  expectInsidePage(svg, "push done (delivered)");
  findTitle(svg, "commanded speed");
  const std::string all = plots_test::svgAllText(svg);
  EXPECT_EQ(all.find("delivered: speed"), std::string::npos) << all;
  // The synthetic trace pushes while psi_push > 0.5 and relocates otherwise.
  bool relocates = false;
  for (const auto& r : trace) relocates = relocates || r.state == "relocate";
  EXPECT_NE(all.find("phase: push"), std::string::npos) << all;
  EXPECT_EQ(all.find("phase: relocate") != std::string::npos, relocates) << all;
  EXPECT_EQ(all.find("phase: approach"), std::string::npos) << "no approach tick, no approach entry\n" << all;
}

TEST(FigureTitles, TrajectoryPanelsStateTheirSampleAboveThePanels) {
  const auto trace = plots_test::sineTrace(200);
  TrajectoryPanel p;
  p.title = "ours, box, w = 1.4 m, one of 22 trials: delivered";
  p.corridor = cp::Corridor(cp::Path({cp::Vec2(0, 0), cp::Vec2(4, 0)}), 1.4, 0.2, 0.2);
  p.trace = trace;
  const std::string sample = "straight path: one example trial per cell (of up to 22 trials per cell)";
  const FigureFiles f = writeTrajectoryPanels(plots_test::freshDir("titles_traj") / "traj", {p}, 2, sample);
  expectInsidePage(f.svg.string(), sample);
  findTitle(f.svg.string(), p.title);
}
