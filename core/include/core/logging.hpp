#pragma once
#include <string>

namespace cp {

/// Sets the global spdlog level from trace|debug|info|warn|error|off; throws
/// InputError naming the value otherwise.
void setupLogging(const std::string& level);

}  // namespace cp
