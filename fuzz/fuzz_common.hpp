#pragma once
// Shared by the libFuzzer harnesses: inputs that must go through a file
// (the readers take paths), and the rule every harness enforces: a reader
// may refuse input only with cp::InputError (exit 2 in the app); any other
// exception escaping it is a finding, because the app would report it as an
// "unexpected error" (exit 3) or, on a worker thread, terminate.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace cp::fuzz {

/// A directory of this process's own (libFuzzer may run several workers).
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("cp_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeScratch(const std::string& name, std::string_view bytes) {
  const auto file = scratchDir() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

/// A broken invariant: reported, then abort() (libFuzzer keeps the input).
[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "FINDING: %s\n", what);
  std::abort();
}

/// Runs `f`; InputError is the expected refusal, anything else aborts (a finding).
template <typename F>
void expectOnlyInputErrors(const char* what, F&& f) {
  try {
    f();
  } catch (const cp::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING: %s threw a non-InputError: %s\n", what, e.what());
    std::abort();
  }
}

}  // namespace cp::fuzz
