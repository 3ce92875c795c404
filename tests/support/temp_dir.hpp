#pragma once
// Folders of the system's temporary directory that the tests make, removed
// once the tests are done with them, so that runs leave nothing behind in
// /tmp (every test process has its own, named by its pid; hundreds piled
// up). A folder of a test that failed is kept, and its path printed, for a
// look at what the test wrote.
//
// - TempDir: a fresh folder owned by one scope (RAII): removed when it goes
//   out of scope, unless the test running then has failed.
// - removeWhenDone(dir): a folder made elsewhere (freshDir, a process-wide
//   folder) removed at the end of the test that made it, or, made outside
//   any test (a suite's set-up), at the end of the test program; kept and
//   printed when that test, or the program, failed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace cp::test {

namespace detail {

inline void removeOrKeep(const std::filesystem::path& dir, bool failed, const std::string& who) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return;
  if (failed) {
    std::printf("[temp dir] kept %s (%s failed)\n", dir.string().c_str(), who.c_str());
    return;
  }
  std::filesystem::remove_all(dir, ec);
}

// The folders to remove once their test (or the program) ends.
class TempDirCleaner : public ::testing::EmptyTestEventListener {
 public:
  void add(std::filesystem::path dir) {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    (test ? of_test_ : of_program_).push_back(std::move(dir));
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const std::string who = std::string(info.test_suite_name()) + "." + info.name();
    for (const auto& d : of_test_) removeOrKeep(d, info.result()->Failed(), who);
    of_test_.clear();
  }
  void OnTestProgramEnd(const ::testing::UnitTest& unit) override {
    for (const auto& d : of_program_) removeOrKeep(d, unit.Failed(), "a test of this program");
    of_program_.clear();
  }

 private:
  std::vector<std::filesystem::path> of_test_, of_program_;
};

// One cleaner per test program (an inline function's static: one across
// all of its translation units), appended to gtest's listeners at first use.
inline TempDirCleaner& cleaner() {
  static TempDirCleaner* c = [] {
    auto* made = new TempDirCleaner;  // gtest's listener list owns it
    ::testing::UnitTest::GetInstance()->listeners().Append(made);
    return made;
  }();
  return *c;
}

}  // namespace detail

/// `dir` removed at the end of the running test (outside a test: of the
/// program), kept and printed if that failed.
inline void removeWhenDone(const std::filesystem::path& dir) { detail::cleaner().add(dir); }

/// <temp>/cp_<name>_<pid>, made if missing (never emptied: every call of
/// one process shares it), removed when done (removeWhenDone).
inline std::filesystem::path processTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cp_" + name + "_" + std::to_string(getpid()));
  std::error_code ec;
  const bool made = std::filesystem::create_directories(dir, ec);
  if (made) removeWhenDone(dir);
  return dir;
}

/// A fresh folder <temp>/cp_<name>_<pid> for one scope: removed when the
/// TempDir goes out of scope, or kept and printed if the test has failed.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("cp_" + name + "_" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    detail::removeOrKeep(path_, ::testing::Test::HasFailure(),
                         test ? std::string(test->test_suite_name()) + "." + test->name() : "the test");
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace cp::test
