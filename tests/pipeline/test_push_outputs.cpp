// summary.json (writeSummaryJson): written whole through a temporary that
// never stays behind; a file that cannot be written at the end of a push is
// a runtime fault (exit 3) naming the file, never a std::filesystem error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/errors.hpp"
#include "error_message.hpp"
#include "fresh_dir.hpp"
#include "pipeline/push_outputs.hpp"

using namespace cp;
using namespace cp::pipeline;
using cp::test::freshDir;
namespace fs = std::filesystem;

TEST(SummaryJson, IsWrittenWholeWithoutATemporary) {
  const fs::path f = freshDir("summary_ok") / "summary.json";
  SessionResult r;
  r.delivered = true;
  r.end_state = "done";
  r.final_error_m = 0.042;
  writeSummaryJson(r, f);
  std::ifstream in(f);
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["delivered"].get<bool>());
  EXPECT_EQ(j["end_state"].get<std::string>(), "done");
  EXPECT_DOUBLE_EQ(j["final_error_m"].get<double>(), 0.042);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(SummaryJson, AFileThatCannotBeReplacedIsARuntimeFaultNamingIt) {
  // summary.json is a folder with a file in it: the rename over it fails.
  const fs::path f = freshDir("summary_dir") / "summary.json";
  fs::create_directories(f / "inside");
  const std::string what = cp::test::messageOf<RuntimeFault>([&] { writeSummaryJson(SessionResult{}, f); });
  EXPECT_EQ(what.rfind(f.string() + ": cannot replace", 0), 0u) << what;
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}
