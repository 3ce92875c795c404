// eval --movers: the routes drawn per trial (deterministic for a seed,
// where each kind says they are), the trial's contacts and clearance from
// the world's truth (a person walked into by a push without the collision
// monitor is a contact; with it, none), and summary.md's Movers section.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "core/errors.hpp"
#include "default_objects.hpp"
#include "eval/mover_scenarios.hpp"
#include "eval/mover_tally.hpp"
#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"

using namespace cp;
using namespace cp::eval;

namespace {

/// Distance of `p` from the path and its arc length there.
PathProjection along(const Path& path, const Vec2& p) { return path.project(p); }

}  // namespace

TEST(MoverScenarios, DeterministicPerSeedAndPlacedAsEachKindSays) {
  const Path path = protocolPath("straight");
  const double w = 1.4;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const MoverScenario a = drawMoverScenario("crossing", path, w, seed);
    const MoverScenario b = drawMoverScenario("crossing", path, w, seed);
    ASSERT_EQ(a.movers.size(), 1u);
    EXPECT_EQ(a.movers[0].start, b.movers[0].start);
    const sim::MoverSpec& m = a.movers[0];
    EXPECT_GE(m.radius, 0.2);
    EXPECT_LE(m.radius, 0.3);
    // Crossing: from outside one edge to outside the other, ahead of the start.
    const PathProjection s0 = along(path, m.start), s1 = along(path, m.route.back().position);
    EXPECT_GT(s0.distance, 0.5 * w + m.radius);
    EXPECT_GT(s1.distance, 0.5 * w + m.radius);
    EXPECT_GE(s0.s, 1.0);
    EXPECT_LT(cross2(path.tangentAt(s0.s), m.start - s0.point) * cross2(path.tangentAt(s1.s), m.route.back().position - s1.point), 0.0);
    EXPECT_GE(m.route.back().speed, 0.5);
    EXPECT_LE(m.route.back().speed, 1.4);
    // Standing: a pause inside the corridor.
    const sim::MoverSpec st = drawMoverScenario("standing", path, w, seed).movers[0];
    ASSERT_EQ(st.route.size(), 2u);
    EXPECT_LT(along(path, st.route[0].position).distance, 0.5 * w);
    EXPECT_GE(st.route[0].pause_s, 5.0);
    // Beside: outside the corridor, never inside it.
    const sim::MoverSpec bs = drawMoverScenario("beside", path, w, seed).movers[0];
    EXPECT_TRUE(bs.route.empty());
    EXPECT_GT(along(path, bs.start).distance, 0.5 * w + bs.radius);
    // Oncoming: starts beyond the goal, leaves the corridor before its first half.
    const sim::MoverSpec on = drawMoverScenario("oncoming", path, w, seed).movers[0];
    EXPECT_GT(along(path, on.start).s, 0.99 * path.length());
    EXPECT_GT(along(path, on.route.back().position).distance, 0.5 * w + on.radius);
    EXPECT_GT(along(path, on.route.back().position).s, 0.5 * path.length());
  }
}

TEST(MoverScenarios, MixedDrawsEveryKindAndUnknownKindsAreRefused) {
  const Path path = protocolPath("sine");
  std::set<std::string> kinds;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) kinds.insert(drawMoverScenario("mixed", path, 1.6, seed).kind);
  EXPECT_EQ(kinds, (std::set<std::string>{"crossing", "oncoming", "standing", "beside"}));
  try {
    drawMoverScenario("running", path, 1.6, 1);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--movers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("running"), std::string::npos) << e.what();
  }
}

TEST(MoverTrials, APersonStandingInTheWayIsNeverTouchedWithTheMonitorAndTouchedWithoutIt) {
  // A person who walks into the corridor ahead and stands there for a while.
  TrialConfig cfg;
  cfg.movers = "standing";
  cfg.time_limit = 120.0;
  const TrialSpec spec{"ours", "straight", 1.4, "large_box", 0, 3};
  const TrialResult with = runTrial(spec, cp::test::defaultObject("large_box"), cfg);
  cfg.scene.monitor.enabled = false;
  const TrialResult without = runTrial(spec, cp::test::defaultObject("large_box"), cfg);
  std::printf("[measured] standing person, monitor on: %d contacts, min clearance %.3f m, stopped %.1f s, %s; "
              "off: %d contacts, min clearance %.3f m\n",
              with.contacts, with.min_clearance_m, with.time_stopped_s, with.reason.c_str(), without.contacts,
              without.min_clearance_m);
  EXPECT_EQ(with.movers_kind, "standing");
  EXPECT_EQ(with.contacts, 0);
  EXPECT_GT(with.min_clearance_m, 0.05);
  EXPECT_GT(with.time_stopped_s, 0.0);
  EXPECT_TRUE(with.delivered) << with.reason;
  EXPECT_GT(without.contacts, 0);
  EXPECT_LT(without.min_clearance_m, kContactTolerance);
  EXPECT_EQ(without.time_stopped_s, 0.0);
}

TEST(MoverTally, SummarySectionCountsContactsAndTheMedianTimeLost) {
  MoverTally tally;
  EXPECT_EQ(tally.markdown(), "");
  for (int i = 0; i < 3; ++i) {
    TrialResult r;
    r.spec.controller = "ours";
    r.movers_kind = i == 0 ? "crossing" : "standing";
    r.delivered = i != 2;
    r.contacts = i == 2 ? 2 : 0;
    r.min_clearance_m = 0.1 * (i + 1);
    r.time_stopped_s = 2.0 * (i + 1);  // 2, 4, 6: median 4
    tally.add(r);
  }
  const std::string md = tally.markdown();
  EXPECT_NE(md.find("| ours | 3 | 2 | 1 | 66.7% | 4.0 | 6.0 | 0.100 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("crossing 1; standing 2."), std::string::npos) << md;
}
