// The console's queue of a tidy run: the object pushed now first, then
// those to come, those skipped for now (with why), the delivered ones in
// their order, and those given up (with why).
#include <gtest/gtest.h>

#include "pipeline/tidy_console.hpp"

using namespace cp;
using namespace cp::pipeline;

TEST(TidyQueue, PushingFirstThenWaitingSkippedDeliveredInOrderAndGivenUp) {
  std::vector<ObjectOutcome> o(6);
  const char* names[] = {"done_second", "waiting", "given_up", "pushed", "done_first", "skipped"};
  for (std::size_t i = 0; i < o.size(); ++i) o[i].name = names[i];
  o[0].delivered = true, o[0].order = 1, o[0].attempts = 1;
  o[4].delivered = true, o[4].order = 0, o[4].attempts = 1;
  o[2].attempts = 2, o[2].reason = "no corridor: no path";
  o[3].attempts = 1;
  o[5].attempts = 1, o[5].reason = "push failed: no progress";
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
  std::vector<ObjectOutcome> o(2);
  o[0].name = "a", o[0].delivered = true, o[0].order = 0, o[0].attempts = 1;
  o[1].name = "b", o[1].attempts = 1, o[1].reason = "timeout";
  const auto q = tidyQueueView({{&o[0], 0.1, Vec2::Zero(), false}, {&o[1], 0.1, Vec2::Zero(), true}}, -1);
  EXPECT_EQ(q[0].status, "delivered");
  EXPECT_EQ(q[1].status, "not delivered");
}
