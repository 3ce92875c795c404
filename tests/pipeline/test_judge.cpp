// The judge of a push: corridor violation of a disc, including one that the
// trial put outside the corridor, and the path lengths.
#include <gtest/gtest.h>

#include "pipeline/push_judge.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {
// A straight corridor along x from 0 to 4 m, 1.0 m wide.
Corridor straight() { return Corridor(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.0, 0.2, 0.1); }
}  // namespace

TEST(ViolationMonitor, ADiscThatCrossesTheEdgeViolates) {
  const Corridor c = straight();
  ViolationMonitor m;
  m.update(c, {1.0, 0.0}, 0.2);
  EXPECT_FALSE(m.violated());
  m.update(c, {1.5, 0.25}, 0.2);  // 0.45 from the path: inside (0.5)
  EXPECT_FALSE(m.violated());
  m.update(c, {2.0, 0.4}, 0.2);  // 0.6: 0.1 past the edge
  EXPECT_TRUE(m.violated());
  EXPECT_NEAR(m.worst(), 0.1, 1e-3);
}

TEST(ViolationMonitor, ADiscThatStartsOutsideAndGoesFurtherOutViolates) {
  const Corridor c = straight();
  ViolationMonitor m;
  m.update(c, {1.0, 0.45}, 0.2);  // starts 0.15 past the edge
  EXPECT_FALSE(m.violated()) << "where the trial put it is not its fault";
  m.update(c, {1.2, 0.44}, 0.2);  // a little closer
  EXPECT_FALSE(m.violated());
  m.update(c, {1.4, 0.50}, 0.2);  // 0.2 past the edge: further out than it started
  EXPECT_TRUE(m.violated());
  EXPECT_NEAR(m.worst(), 0.05, 1e-3);
}

TEST(ViolationMonitor, ADiscThatNeverEntersButNeverGoesFurtherOutIsNotBlamed) {
  const Corridor c = straight();
  ViolationMonitor m;
  for (int k = 0; k < 20; ++k) m.update(c, {0.5 + 0.1 * k, 0.45 - 0.001 * k}, 0.2);
  EXPECT_FALSE(m.violated());
  EXPECT_EQ(m.worst(), 0.0);
}

TEST(ViolationMonitor, OnceInsideTheEdgeIsTheLimit) {
  const Corridor c = straight();
  ViolationMonitor m;
  m.update(c, {1.0, 0.45}, 0.2);  // outside at the start
  m.update(c, {1.2, 0.1}, 0.2);   // inside
  m.update(c, {1.4, 0.35}, 0.2);  // 0.05 past the edge: less than at the start, but it was inside
  EXPECT_TRUE(m.violated());
}

TEST(PushJudge, PathLengthsAndEitherDiscViolates) {
  const Corridor c = straight();
  PushJudge j(c, 0.2, 0.1);
  j.update({0.0, 0.0}, {0.5, 0.0});
  j.update({1.0, 0.0}, {1.5, 0.0});
  j.update({1.0, 0.3}, {1.5, 0.0});  // robot rim 0.3 + 0.2 = 0.5 from the path: on the edge
  EXPECT_FALSE(j.violated());
  j.update({1.0, 0.4}, {1.5, 0.0});  // rim 0.6: 0.1 past the edge
  EXPECT_NEAR(j.robotPath(), 1.4, 1e-9);
  EXPECT_NEAR(j.objectPath(), 1.0, 1e-9);
  EXPECT_TRUE(j.violated());
  EXPECT_NEAR(j.worstViolation(), 0.1, 1e-6);
}
