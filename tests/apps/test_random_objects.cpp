// Objects the skill was never tuned on, through the command a user runs:
// `corridor_push eval --objects random:20` (sim/README.md's random family:
// any shape, mass, friction, centre of mass and rolling axis) with `ours` on
// the straight path at w = 1.4 m, noisy sensing, one trial each. Seeded, so
// the count is the same on every run; it is printed for the record. The bound
// guards what the skill reaches today (17 of 20 on this seed, measured, with
// and without the object's yaw and stall_fit_time; the three left are two
// rails, easy-axis ratio <= 0.15, and a light object pushed out of the
// corridor). The aim is 18, but the `oracle` controller, which reads the
// simulator's true model, fails the same three (two delivered with a
// corridor violation, one "no progress"): on this seed 17 is what is
// feasible.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "process.hpp"

using cp::test::csvCells;
using cp::test::run;
using cp::test::tempDir;

namespace {

struct Counts {
  int trials = 0, delivered = 0, succeeded = 0;
  std::string failures;  ///< object and reason of each trial that did not succeed
};

Counts countTrials(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  Counts c;
  if (!std::getline(in, line)) return c;
  const std::vector<std::string> head = csvCells(line);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    return head.size();
  };
  const std::size_t object = column("object"), delivered = column("delivered"), success = column("success");
  const std::size_t reason = column("reason");
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csvCells(line);
    if (cells.size() < head.size()) continue;
    ++c.trials;
    c.delivered += cells[delivered] == "1";
    if (cells[success] == "1")
      ++c.succeeded;
    else
      c.failures += " " + cells[object] + " (" + cells[reason] + ")";
  }
  return c;
}

}  // namespace

TEST(RandomObjects, TwentyDrawnObjectsOnTheStraightPathAtOnePointFourMostlySucceed) {
  const std::string dir = tempDir("random_objects_straight");
  const auto r = run({"eval", "--objects", "random:20", "--object-seed", "4", "--controllers", "ours", "--paths",
                      "straight", "--widths", "1.4", "--trials", "1", "--jobs", "2", "--no-figures", "--out",
                      dir + "/out"},
                     dir + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const Counts c = countTrials(dir + "/out/trials.csv");
  ASSERT_EQ(c.trials, 20);
  std::printf("[measured] random:20 --object-seed 4, ours, straight, w = 1.4: %d delivered, %d without violation;"
              " not:%s\n",
              c.delivered, c.succeeded, c.failures.c_str());
  EXPECT_GE(c.succeeded, 17) << "not succeeded:" << c.failures;
}
