// ParamDecl: one declaration per key reads a YAML section (numbers of every
// width, flags, strings with their choices), refuses an undeclared key with
// the nearest declared one, refuses a value outside its range naming file,
// key and value, checks a struct built in code, and writes the docs table.
#include <gtest/gtest.h>

#include "core/declared_params.hpp"
#include "error_message.hpp"

using namespace cp;

namespace {

struct Knobs {
  double gain = 0.5;
  float blur = 0.8f;
  int passes = 2;
  unsigned steps = 3;
  std::uint64_t seed = 1;
  bool enabled = true;
  std::string mode = "fast";
};

const std::vector<std::string> kModes = {"fast", "slow"};

const std::vector<ParamDecl<Knobs>>& decls() {
  static const std::vector<ParamDecl<Knobs>> d = {
      {"gain", &Knobs::gain, 0, 1, "", "a gain", nullptr, true},
      {"blur", &Knobs::blur, -5, 10, "px", "a blur"},
      {"passes", &Knobs::passes, 0, 10, "", "passes"},
      {"steps", &Knobs::steps, 0, 1000, "", "steps"},
      {"seed", &Knobs::seed, 0, 1e9, "", "a seed"},
      {"enabled", &Knobs::enabled, 0, 1, "", "on or off"},
      {"mode", &Knobs::mode, 0, 0, "", "how", &kModes},
  };
  return d;
}

YamlReader section(const std::string& text) { return YamlReader(YAML::Load(text), "scene.yaml", "knobs"); }
std::string errorOf(const std::string& text) {
  return test::messageOf([&] { (void)readDeclared(section(text), decls()); });
}

}  // namespace

TEST(DeclaredParams, EveryKindIsReadOverTheDefaults) {
  const Knobs k = readDeclared(section("{gain: 0.25, blur: 1.5, passes: 4, steps: 7, seed: 99, enabled: false, mode: slow}"), decls());
  EXPECT_EQ(k.gain, 0.25);
  EXPECT_EQ(k.blur, 1.5f);
  EXPECT_EQ(k.passes, 4);
  EXPECT_EQ(k.steps, 7u);
  EXPECT_EQ(k.seed, 99u);
  EXPECT_FALSE(k.enabled);
  EXPECT_EQ(k.mode, "slow");
  const Knobs defaults = readDeclared(section("{}"), decls());
  EXPECT_EQ(defaults.passes, 2);
  EXPECT_EQ(defaults.mode, "fast");
}

TEST(DeclaredParams, StartsFromTheValuesGiven) {
  Knobs start;
  start.passes = 9;
  EXPECT_EQ(readDeclared(section("{gain: 0.25}"), decls(), start).passes, 9);
}

TEST(DeclaredParams, UndeclaredKeyNamesTheNearestDeclaredOne) {
  EXPECT_NE(errorOf("{pases: 3}").find("scene.yaml: knobs.pases: unknown key (did you mean 'passes'?)"), std::string::npos)
      << errorOf("{pases: 3}");
  const std::string far = errorOf("{zzzzzzzz: 3}");
  EXPECT_NE(far.find("knobs.zzzzzzzz: unknown key"), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("(the keys: gain, blur, passes, steps, seed, enabled, mode)"), std::string::npos) << far;
}

TEST(DeclaredParams, BadValuesNameFileKeyAndValue) {
  EXPECT_NE(errorOf("{gain: 0}").find("scene.yaml: knobs.gain: must be in (0, 1] (got 0)"), std::string::npos);
  EXPECT_NE(errorOf("{blur: 11}").find("scene.yaml: knobs.blur: must be in [-5, 10] px (got 11)"), std::string::npos);
  EXPECT_NE(errorOf("{passes: 11}").find("scene.yaml: knobs.passes: must be in [0, 10] (got 11)"), std::string::npos);
  EXPECT_NE(errorOf("{passes: 2.5}").find("scene.yaml: knobs.passes"), std::string::npos);
  EXPECT_NE(errorOf("{enabled: maybe}").find("scene.yaml: knobs.enabled"), std::string::npos);
  EXPECT_NE(errorOf("{mode: medium}").find("scene.yaml: knobs.mode: must be one of fast, slow (got 'medium')"),
            std::string::npos);
}

TEST(DeclaredParams, AStructBuiltInCodeIsCheckedAgainstTheSameRanges) {
  Knobs k;
  EXPECT_NO_THROW(checkDeclared(k, decls(), "knobs"));
  k.steps = 1001;
  EXPECT_NE(test::messageOf([&] { checkDeclared(k, decls(), "knobs"); }).find("knobs.steps: must be in [0, 1000] (got 1001)"),
            std::string::npos);
  k = Knobs{};
  k.mode = "medium";
  EXPECT_NE(test::messageOf([&] { checkDeclared(k, decls(), "knobs"); }).find("knobs.mode: must be one of"), std::string::npos);
}

TEST(DeclaredParams, TheTableShowsDefaultsRangesAndChoices) {
  const std::string t = declaredMarkdownTable(decls());
  EXPECT_NE(t.find("| `gain` | 0.5 | (0, 1] |  | a gain |"), std::string::npos) << t;
  EXPECT_NE(t.find("| `blur` | 0.8 | [-5, 10] | px | a blur |"), std::string::npos) << t;
  EXPECT_NE(t.find("| `enabled` | true | true / false |"), std::string::npos) << t;
  EXPECT_NE(t.find("| `mode` | fast | fast / slow |"), std::string::npos) << t;
}
