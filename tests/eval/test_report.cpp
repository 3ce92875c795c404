#include <gtest/gtest.h>

#include "eval/report.hpp"
#include "fake_results.hpp"

using namespace cp::eval;

using eval_test::fakeResult;

TEST(Report, SummaryCountsSuccessAndDeliverySeparately) {
  std::vector<TrialResult> rs = {
      fakeResult("paper", "sine", 1.6, true, false), fakeResult("paper", "sine", 1.6, true, true),
      fakeResult("paper", "sine", 1.6, false, false), fakeResult("paper", "sine", 1.6, true, false)};
  const std::string md = summaryMarkdown(rs);
  // 2 of 4 successes, 3 of 4 deliveries.
  EXPECT_NE(md.find("| sine | 50% (4) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sine | 75% (4) |"), std::string::npos) << md;
  EXPECT_NE(md.find("Paper, Table I"), std::string::npos);
}
