#pragma once
// A fresh folder per test under the system's temporary directory, removed
// when the test ends (kept and printed if it failed: temp_dir.hpp).
#include <filesystem>
#include <string>

#include "temp_dir.hpp"

namespace plots_test {

inline std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("cp_plots_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  cp::test::removeWhenDone(dir);
  return dir;
}

}  // namespace plots_test
