#pragma once
// An empty folder of the system's temporary directory for one test, named
// by the test and the process, so that tests run in parallel never share one;
// removed when the test that made it ends (kept and printed if it failed:
// temp_dir.hpp).
#include <unistd.h>

#include <filesystem>
#include <string>

#include "temp_dir.hpp"

namespace cp::test {

inline std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cp_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  removeWhenDone(dir);
  return dir;
}

}  // namespace cp::test
