// The console's queue of a tidy run: the object pushed now first, then
// those to come, those skipped for now (with why), the delivered ones in
// their order, and those given up (with why).
#include <gtest/gtest.h>

#include "pipeline/tidy_console.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

ObjectOutcome outcome(const std::string& name, bool delivered, int order, int attempts, const std::string& reason = {}) {
  ObjectOutcome o;
  o.name = name;
  o.delivered = delivered;
  o.order = order;
  o.attempts = attempts;
  o.reason = reason;
  return o;
}

}  // namespace

TEST(TidyQueue, PushingFirstThenWaitingSkippedDeliveredInOrderAndGivenUp) {
  const std::vector<ObjectOutcome> o{outcome("done_second", true, 1, 1),
                                     outcome("waiting", false, -1, 0),
                                     outcome("given_up", false, -1, 2, "no corridor: no path"),
                                     outcome("pushed", false, -1, 1),
                                     outcome("done_first", true, 0, 1),
                                     outcome("skipped", false, -1, 1, "push failed: no progress")};
  std::vector<TidyQueueEntry> entries;
  for (std::size_t i = 0; i < o.size(); ++i) entries.push_back({&o[i], 0.2, Vec2(static_cast<double>(i), 0.0), i == 2});

  const auto q = tidyQueueView(entries, 3);
  ASSERT_EQ(q.size(), 6u);
  const std::vector<std::pair<std::string, std::string>> want{{"pushed", "pushing"},        {"waiting", "waiting"},
                                                              {"skipped", "skipped"},       {"done_first", "delivered"},
                                                              {"done_second", "delivered"}, {"given_up", "not delivered"}};
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(q[k].name, want[k].first) << k;
    EXPECT_EQ(q[k].status, want[k].second) << k;
  }
  EXPECT_EQ(q[3].order, 1);
  EXPECT_EQ(q[4].order, 2);
  EXPECT_EQ(q[0].order, -1);
  EXPECT_EQ(q[2].reason, "push failed: no progress");
  EXPECT_EQ(q[5].reason, "no corridor: no path");
  EXPECT_TRUE(q[1].reason.empty());
  EXPECT_DOUBLE_EQ(q[0].position.x(), 3.0);  // each keeps where it was seen
  EXPECT_DOUBLE_EQ(q[0].radius, 0.2);
}

TEST(TidyQueue, AfterTheRunNothingIsPushing) {
  const std::vector<ObjectOutcome> o{outcome("a", true, 0, 1), outcome("b", false, -1, 1, "timeout")};
  const auto q = tidyQueueView({{&o[0], 0.1, Vec2::Zero(), false}, {&o[1], 0.1, Vec2::Zero(), true}}, -1);
  EXPECT_EQ(q[0].status, "delivered");
  EXPECT_EQ(q[1].status, "not delivered");
}
