#include "robot_io/driver.hpp"

namespace cp::robot_io {

const char* toString(ConnectionState s) {
  switch (s) {
    case ConnectionState::Disconnected: return "disconnected";
    case ConnectionState::Connecting: return "connecting";
    case ConnectionState::Connected: return "connected";
    case ConnectionState::Degraded: return "degraded";
    case ConnectionState::Failed: return "failed";
  }
  return "unknown";
}

}  // namespace cp::robot_io
