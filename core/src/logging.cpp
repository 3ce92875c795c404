#include "core/logging.hpp"

#include <spdlog/spdlog.h>

#include "core/errors.hpp"

namespace cp {

void setupLogging(const std::string& level) {
  const auto lvl = spdlog::level::from_str(level);
  // from_str maps unknown names to "off"; only "off" itself may mean off.
  if (lvl == spdlog::level::off && level != "off")
    throw InputError("--log-level: unknown level '" + level + "' (trace|debug|info|warn|error|off)");
  spdlog::set_level(lvl);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
}

}  // namespace cp
