#include <gtest/gtest.h>

#include "eval/report.hpp"

using namespace cp::eval;

namespace {
TrialResult result(const std::string& ctrl, const std::string& path, double w, bool delivered, bool violated) {
  TrialResult r;
  r.spec = {ctrl, path, w, "box", 0, 1};
  r.delivered = delivered;
  r.corridor_violated = violated;
  return r;
}
}  // namespace

TEST(Report, SummaryCountsSuccessAndDeliverySeparately) {
  std::vector<TrialResult> rs = {result("paper", "sine", 1.6, true, false), result("paper", "sine", 1.6, true, true),
                                 result("paper", "sine", 1.6, false, false), result("paper", "sine", 1.6, true, false)};
  const std::string md = summaryMarkdown(rs);
  // 2 of 4 successes, 3 of 4 deliveries.
  EXPECT_NE(md.find("| sine | 50% (4) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sine | 75% (4) |"), std::string::npos) << md;
  EXPECT_NE(md.find("Paper, Table I"), std::string::npos);
}
