// The planner's parameters, declared once: the scene's `planner:` read
// through the declarations (unknown keys with a hint, ranges naming file,
// key and value), PlannerParams::validate checking the same ranges, and the
// table in docs/formats.md generated from them.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "error_message.hpp"
#include "formats_table.hpp"
#include "planning/planner_config.hpp"

using namespace cp;
using namespace cp::planning;

namespace {
YamlReader planner(const std::string& text) { return YamlReader(YAML::Load(text), "scene.yaml", "planner"); }
std::string errorOf(const std::string& text) {
  return test::messageOf([&] { (void)plannerParamsFromYaml(planner(text)); });
}
}  // namespace

TEST(PlannerParams, KeysOverrideTheDefaults) {
  const PlannerParams p =
      plannerParamsFromYaml(planner("{algorithm: rrtstar, time_limit: 2.5, seed: 7, smoothing_steps: 4, lattice_fallback: false}"));
  EXPECT_EQ(p.algorithm, "rrtstar");
  EXPECT_EQ(p.time_limit, 2.5);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.smoothing_steps, 4u);
  EXPECT_FALSE(p.lattice_fallback);
  EXPECT_EQ(p.grid_search_cells, PlannerParams{}.grid_search_cells);
}

TEST(PlannerParams, UnknownKeyNamesTheNearestDeclaredOne) {
  const std::string e = errorOf("{time_limt: 2}");
  EXPECT_NE(e.find("scene.yaml: planner.time_limt: unknown key (did you mean 'time_limit'?)"), std::string::npos) << e;
}

TEST(PlannerParams, ValuesOutsideTheirRangeNameFileKeyAndValue) {
  std::string e = errorOf("{time_limit: 0}");
  EXPECT_NE(e.find("scene.yaml: planner.time_limit: must be in (0, 600] s (got 0)"), std::string::npos) << e;
  e = errorOf("{grid_search_cells: 0}");
  EXPECT_NE(e.find("scene.yaml: planner.grid_search_cells: must be in [1, 1e+08] (got 0)"), std::string::npos) << e;
  e = errorOf("{tighten_passes: 2.5}");
  EXPECT_NE(e.find("scene.yaml: planner.tighten_passes"), std::string::npos) << e;
  e = errorOf("{algorithm: rrt}");
  EXPECT_NE(e.find("scene.yaml: planner.algorithm: must be one of rrtconnect, rrtstar"), std::string::npos) << e;
}

TEST(PlannerParams, ValidateChecksTheDeclaredRanges) {
  PlannerParams p;
  EXPECT_NO_THROW(p.validate());
  p.smoothing_steps = 1001;
  EXPECT_NE(test::messageOf([&] { p.validate(); }).find("planner.smoothing_steps: must be in [0, 1000] (got 1001)"),
            std::string::npos);
}

TEST(PlannerParams, FormatsTableIsTheDeclarations) {
  test::expectFormatsTable("planner", "plannerParamsMarkdownTable", plannerParamsMarkdownTable());
}
