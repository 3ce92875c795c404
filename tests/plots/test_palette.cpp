// The figures draw the scene's things in core's palette (core/palette.hpp),
// the colours the console is served and the camera overlay uses: robot,
// object, path, corridor edge and target points, read back from the SVG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "core/palette.hpp"
#include "plots/trajectory_figure.hpp"
#include "fixtures/synthetic_trace.hpp"
#include "test_dirs.hpp"

using namespace cp::plots;

namespace {
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}
}  // namespace

TEST(FigurePalette, TrajectoryColoursAreCorePalettes) {
  const auto trace = plots_test::sineTrace(200);
  TrajectoryPanel p;
  p.title = "palette";
  p.corridor = cp::Corridor(cp::Path({cp::Vec2(0, 0), cp::Vec2(4, 0)}), 1.4, 0.2, 0.2);
  p.trace = trace;
  const FigureFiles f = writeTrajectoryPanels(plots_test::freshDir("palette") / "traj", {p});
  std::ifstream in(f.svg);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  namespace pal = cp::palette;
  for (const auto& [thing, colour] : {std::pair{"robot", pal::kRobot}, {"object", pal::kObject}, {"path", pal::kPath},
                                      {"corridor edge", pal::kCorridorEdge}})
    EXPECT_NE(svg.find("stroke=\"" + upper(pal::hex(colour)) + "\""), std::string::npos) << thing;
  EXPECT_NE(svg.find("fill=\"" + upper(pal::hex(pal::kTarget)) + "\""), std::string::npos) << "target points";
}
