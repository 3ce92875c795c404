// The Robotino REST replies (robot_io/robotino_protocol.hpp): odometry,
// bumper, distance sensors and power, from any body. The parsers report
// errors by returning nullopt; nothing may throw, and what they accept must
// be finite.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_common.hpp"
#include "robot_io/robotino_protocol.hpp"

using cp::fuzz::finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  std::string error;
  try {
    if (const auto odo = cp::robot_io::parseOdometry(body, error)) {
      for (double v : {odo->x, odo->y, odo->phi, odo->vx, odo->vy, odo->omega})
        if (!std::isfinite(v)) finding("parseOdometry accepted a non-finite value");
    }
    (void)cp::robot_io::parseBumper(body, error);
    if (const auto d = cp::robot_io::parseDistances(body, error))
      for (double v : *d)
        if (!std::isfinite(v)) finding("parseDistances accepted a non-finite distance");
    if (const auto p = cp::robot_io::parsePower(body, error))
      if (!std::isfinite(p->voltage) || !std::isfinite(p->current)) finding("parsePower accepted a non-finite value");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING: a Robotino reply parser threw: %s\n", e.what());
    std::abort();
  }
  return 0;
}
