#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

TEST(Report, TheObjectOnlyJudgeIsReportedBesideThePapersCriterionNotInsteadOfIt) {
  // Robot out, object in: no success by the paper's criterion (robot or
  // object), a success by the object's disc alone; object out: neither.
  std::vector<TrialResult> rs = {fakeResult("authors", "sine", 1.4, true, true),
                                 fakeResult("authors", "sine", 1.4, true, true),
                                 fakeResult("authors", "sine", 1.4, true, false),
                                 fakeResult("authors", "sine", 1.4, false, false)};
  rs[1].object_violated = true;
  EXPECT_FALSE(rs[0].success());
  EXPECT_TRUE(rs[0].successObjectOnly());
  EXPECT_FALSE(rs[1].successObjectOnly());
  const std::string md = summaryMarkdown(rs);
  const auto at = md.find("object's disc alone");
  ASSERT_NE(at, std::string::npos) << md;
  EXPECT_NE(md.find("| sine | 25% (4) |"), std::string::npos) << md;     // success: 1 of 4
  EXPECT_NE(md.find("| sine | 50% (4) |", at), std::string::npos) << md;  // object only: 2 of 4
  const auto file = std::filesystem::temp_directory_path() / "cp_eval_report_object_only.csv";
  writeTrialsCsv(rs, file);
  std::ifstream in(file);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_NE(header.find(",max_violation_m,object_violated,success_object_only"), std::string::npos) << header;
  // The two columns right after max_violation_m (more columns follow them).
  const auto columnsAfterViolation = [](const std::string& row) {
    std::size_t at = 0;
    for (int i = 0; i < 14; ++i) at = row.find(',', at) + 1;
    return row.substr(at, 3);
  };
  EXPECT_EQ(columnsAfterViolation(first), "0,1") << first;
  EXPECT_EQ(columnsAfterViolation(second), "1,0") << second;
}
