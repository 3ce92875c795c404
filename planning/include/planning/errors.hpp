#pragma once
#include <stdexcept>
#include <string>

namespace cp::planning {

/// No collision-free path for the object between start and goal (exit 1: the
/// task cannot be done, the input itself was fine).
class Unreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cp::planning
