#pragma once
// The project's default object set (data/objects.yaml), loaded once per test
// binary: what every test of a simulated push or rendering starts from.
#include <string>
#include <vector>

#include "sim/object_set.hpp"

namespace cp::test {

inline const std::vector<sim::ObjectSpec>& defaultObjects() {
  static const std::vector<sim::ObjectSpec> set = sim::loadObjectSet(sim::defaultObjectSetPath(CP_SOURCE_DIR));
  return set;
}

inline const sim::ObjectSpec& defaultObject(const std::string& name) {
  return sim::findObject(defaultObjects(), name);
}

}  // namespace cp::test
