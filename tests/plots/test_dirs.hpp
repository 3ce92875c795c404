#pragma once
// A fresh folder per test under the system's temporary directory.
#include <filesystem>
#include <string>

namespace plots_test {

inline std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("cp_plots_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace plots_test
