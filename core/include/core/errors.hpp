#pragma once
// The three ways a command ends badly, each with its exit code
// (docs/cli.md): the task failed (1), bad usage or input (2), a runtime
// fault after a safe stop (3). Messages name the file, key or value.
#include <stdexcept>
#include <string>

namespace cp {

enum ExitCode : int { kExitOk = 0, kExitTaskFailed = 1, kExitBadInput = 2, kExitRuntimeFault = 3 };

/// Bad usage or bad input: a missing file, a malformed key, a value out of range.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A fault at run time (robot unreachable, camera lost, stale perception).
class RuntimeFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cp
