#pragma once
// The message of the error a call throws, for tests that assert what a
// message names (the file, the key, the value).
#include <functional>
#include <string>

#include "core/errors.hpp"

namespace cp::test {

/// The message of the `E` that `f` throws; empty when it throws none (any
/// other exception goes on, and fails the test).
template <typename E = InputError>
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace cp::test
