// The figures of success against object properties, from the trials of a
// sweep: a heat map per controller when an object is anisotropic, a chart
// per property whose values fall into two bins or more, nothing otherwise.
#include <gtest/gtest.h>

#include <filesystem>

#include "../plots/svg_text.hpp"
#include "eval/object_figures.hpp"
#include "fake_results.hpp"
#include "fresh_dir.hpp"

using namespace cp;
using namespace cp::eval;
namespace fs = std::filesystem;

namespace {

sim::ObjectSpec cart(const std::string& name, double mass, double ratio, double yaw) {
  sim::ObjectSpec o;
  o.name = name;
  o.mass = mass;
  o.parts = {sim::makeBoxPart(0.30, 0.20)};
  o.friction.easy_axis_ratio = ratio;
  o.friction.easy_axis_yaw = yaw;
  sim::finalizeObjectSpec(o, name);
  return o;
}

TrialResult fake(const std::string& controller, const std::string& object, bool success) {
  TrialResult r = eval_test::fakeResult(controller, "straight", 1.4, success, false);
  r.spec.object = object;
  return r;
}

std::string svgText(const fs::path& f) { return plots_test::svgAllText(f.string()); }

}  // namespace

TEST(ObjectFigures, AHeatMapPerControllerAndAChartPerVaryingProperty) {
  // A diagonal caster cart (1.2 kg, ratio 0.15 at 45 deg) and a heavy
  // isotropic box (5 kg): anisotropy and mass vary, friction and centre of mass do not.
  ObjectTally t({cart("diagonal", 1.2, 0.15, 0.785), cart("heavy", 5.0, 1.0, 0.0)});
  t.add(fake("ours", "diagonal", true));
  t.add(fake("ours", "heavy", false));
  t.add(fake("oracle", "diagonal", true));
  t.add(fake("oracle", "heavy", true));
  EXPECT_EQ(t.counts("ours", "diagonal").success, 1);
  EXPECT_EQ(t.counts("ours", "heavy").trials, 1);
  EXPECT_EQ(t.counts("ours", "heavy").success, 0);

  const fs::path out = cp::test::freshDir("object_figures");
  const std::vector<std::string> written = t.writeFigures(out);
  EXPECT_EQ(written, (std::vector<std::string>{"anisotropy_ours", "anisotropy_oracle", "success_vs_mass"}));
  for (const auto& stem : written)
    for (const std::string ext : {".png", ".svg"}) {
      ASSERT_TRUE(fs::exists(out / (stem + ext))) << stem << ext;
      EXPECT_GT(fs::file_size(out / (stem + ext)), 1000u) << stem << ext;
    }
  EXPECT_FALSE(fs::exists(out / "success_vs_floor_friction.png"));
  EXPECT_FALSE(fs::exists(out / "success_vs_com_offset.png"));
  const std::string heat = svgText(out / "anisotropy_ours.svg");
  EXPECT_NE(heat.find("success over the rolling axis"), std::string::npos);
  EXPECT_NE(heat.find("100% (1)"), std::string::npos);  // the cart's cell: 30-60 deg, ratio 0.1-0.2
  const std::string mass = svgText(out / "success_vs_mass.svg");
  EXPECT_NE(mass.find("mass [kg]"), std::string::npos);
  EXPECT_NE(mass.find("n = 1"), std::string::npos);
}

TEST(ObjectFigures, NoneWithoutTheData) {
  ObjectTally t({cart("plain", 1.0, 1.0, 0.0)});
  t.add(fake("ours", "plain", true));
  t.add(fake("ours", "unknown", true));  // not in the set: counted nowhere
  const fs::path out = cp::test::freshDir("object_figures_none");
  EXPECT_TRUE(t.writeFigures(out).empty());
  EXPECT_TRUE(fs::is_empty(out));
}
