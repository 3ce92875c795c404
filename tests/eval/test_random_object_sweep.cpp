// eval --objects random:N: the drawn set is written to the output folder as
// objects.yaml, and that file given back as the object file reproduces the
// same trials.csv rows; options that do not go together are refused; the
// tables per object class count each trial in its classes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "eval/batch.hpp"
#include "eval/class_tally.hpp"
#include "eval/object_choice.hpp"
#include "eval/protocol.hpp"
#include "eval/report.hpp"
#include "fake_results.hpp"
#include "fresh_dir.hpp"
#include "sim/object_set.hpp"

using namespace cp;
using namespace cp::eval;

namespace {

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path shippedObjects() { return sim::defaultObjectSetPath(CP_SOURCE_DIR); }

// trials.csv of one cheap sweep (noisy sensing, one trial per object, the
// straight path, a 30 s limit) over the chosen objects.
std::string sweepCsv(const SweepObjects& objects, const std::filesystem::path& file) {
  ProtocolOptions proto;
  proto.controllers = {"ours"};
  proto.paths = {"straight"};
  proto.widths = {1.4};
  proto.trials = 1;
  proto.objects = objects.swept;
  std::vector<std::string> names;
  for (const sim::ObjectSpec& o : objects.set) names.push_back(o.name);
  TrialConfig cfg;
  cfg.sensing = "noisy";
  cfg.time_limit = 30.0;
  writeTrialsCsv(runBatch(expandTrials(proto, names), objects.set, cfg, 2), file);
  return readAll(file);
}

std::string errorOf(const ObjectChoice& choice) {
  try {
    chooseSweepObjects(choice, shippedObjects(), sim::WorldParams{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RandomObjectSweep, WrittenSetGivenBackReproducesTheTrials) {
  const auto dir = cp::test::freshDir("random_object_sweep");
  ObjectChoice drawn_choice;
  drawn_choice.objects = "random:4";
  drawn_choice.object_seed = 5;
  const SweepObjects drawn = chooseSweepObjects(drawn_choice, shippedObjects(), sim::WorldParams{});
  ASSERT_TRUE(drawn.drawn);
  ASSERT_EQ(drawn.set.size(), 4u);
  EXPECT_TRUE(drawn.swept.empty());  // every drawn object
  writeDrawnObjects(drawn, dir);
  ASSERT_TRUE(std::filesystem::exists(dir / "objects.yaml"));
  EXPECT_NE(readAll(dir / "objects.yaml").find("random:4 --object-seed 5"), std::string::npos);

  const std::string first = sweepCsv(drawn, dir / "drawn.csv");
  ObjectChoice again;
  again.objects_file = dir / "objects.yaml";
  const SweepObjects reread = chooseSweepObjects(again, shippedObjects(), sim::WorldParams{});
  EXPECT_FALSE(reread.drawn);
  const std::string second = sweepCsv(reread, dir / "reread.csv");
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 5);  // header + 4 trials
  EXPECT_NE(first.find("s5_0_"), std::string::npos) << first;
  EXPECT_EQ(first, second);

  // One trial alone, by name from the written file: the same row.
  ObjectChoice one;
  one.objects = drawn.set[2].name;
  one.objects_file = dir / "objects.yaml";
  const std::string alone = sweepCsv(chooseSweepObjects(one, shippedObjects(), sim::WorldParams{}), dir / "one.csv");
  std::istringstream rows(first);
  std::string header, row;
  std::getline(rows, header);
  for (int i = 0; i <= 2; ++i) std::getline(rows, row);
  EXPECT_EQ(alone, header + "\n" + row + "\n");
}

TEST(RandomObjectSweep, ObjectOptionsThatDoNotGoTogetherAreRefused) {
  ObjectChoice c;
  c.objects = "random:4";
  c.objects_file = "/tmp/objects.yaml";
  EXPECT_NE(errorOf(c).find("--objects-file"), std::string::npos) << errorOf(c);
  c = {};
  c.object_seed = 3;
  EXPECT_NE(errorOf(c).find("--object-seed"), std::string::npos) << errorOf(c);
  c = {};
  c.objects = "random:0";
  EXPECT_NE(errorOf(c).find("--objects"), std::string::npos) << errorOf(c);
  c = {};
  c.objects = "teapot";
  EXPECT_NE(errorOf(c).find("teapot"), std::string::npos) << errorOf(c);
  // A set read from a file is not written again.
  c = {};
  const auto dir = cp::test::freshDir("random_object_sweep_file");
  writeDrawnObjects(chooseSweepObjects(c, shippedObjects(), sim::WorldParams{}), dir);
  EXPECT_FALSE(std::filesystem::exists(dir / "objects.yaml"));
}

TEST(ClassTally, CountsEachTrialInItsClasses) {
  const std::vector<sim::ObjectSpec> shipped = sim::loadObjectSet(shippedObjects());
  std::vector<sim::ObjectSpec> set{sim::findObject(shipped, "small_cylinder"), sim::findObject(shipped, "wheeled_toy"),
                                   sim::findObject(shipped, "l_shape")};
  ClassTally tally(set);
  auto result = [](const std::string& object, double w, bool delivered, bool violated) {
    TrialResult r = eval_test::fakeResult("ours", "straight", w, delivered, violated);
    r.spec.object = object;
    return r;
  };
  tally.add(result("small_cylinder", 1.4, true, false));
  tally.add(result("wheeled_toy", 1.4, true, true));
  tally.add(result("wheeled_toy", 1.4, false, false));
  tally.add(result("l_shape", 1.0, true, false));
  tally.add(result("teapot", 1.4, true, false));  // not in the set: no class
  EXPECT_EQ(tally.counts("circle", "ours", "straight", 1.4).trials, 1u);
  EXPECT_EQ(tally.counts("circle", "ours", "straight", 1.4).success, 1u);
  const ClassTally::Counts box = tally.counts("box", "ours", "straight", 1.4);
  EXPECT_EQ(box.trials, 2u);
  EXPECT_EQ(box.success, 0u);
  EXPECT_EQ(box.delivered, 1u);
  const ClassTally::Counts aniso = tally.counts("anisotropic", "ours", "straight", 1.4);
  EXPECT_EQ(aniso.trials, 2u);  // the toy is a box and anisotropic
  const ClassTally::Counts rail = tally.counts("rail", "ours", "straight", 1.4);
  EXPECT_EQ(rail.trials, 2u);  // and a rail (easy_axis_ratio 0.08)
  EXPECT_EQ(rail.delivered, 1u);
  EXPECT_EQ(tally.objectsIn("rail"), 1);
  EXPECT_EQ(tally.counts("union", "ours", "straight", 1.0).success, 1u);
  EXPECT_EQ(tally.counts("union", "ours", "straight", 1.4).trials, 0u);
  EXPECT_EQ(tally.objectsIn("polygon"), 0);
  const std::string md = tally.markdown();
  EXPECT_NE(md.find("### box (1 object)"), std::string::npos) << md;
  EXPECT_NE(md.find("### rail (1 object)"), std::string::npos) << md;
  EXPECT_NE(md.find("| ours | straight | 0% / 50% (2) | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("No objects of the set in: polygon."), std::string::npos) << md;
  // The summary carries the tables before the paper's Table I.
  SummaryOptions opts;
  opts.sections = md;
  const std::string summary = summaryMarkdown(std::vector<TrialResult>{result("l_shape", 1.4, true, false)}, opts);
  EXPECT_LT(summary.find("## Per object class"), summary.find("## Paper, Table I"));
}
