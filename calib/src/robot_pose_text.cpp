#include "calib/robot_pose_text.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/errors.hpp"

namespace cp::calib {

namespace {

/// One number of a pose; an angle may end in "deg".
double parseNumber(const std::string& text, bool angle, const std::string& spec) {
  std::string t = text;
  double scale = 1.0;
  if (angle && t.size() > 3 && t.compare(t.size() - 3, 3, "deg") == 0) {
    t.resize(t.size() - 3);
    scale = M_PI / 180.0;
  }
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
    throw InputError("--view '" + spec + "': '" + text + "' is not a number");
  return v * scale;
}

}  // namespace

std::optional<Pose2> parsePoseText(const std::string& text, const std::string& spec) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3) return std::nullopt;
  return Pose2{parseNumber(parts[0], false, spec), parseNumber(parts[1], false, spec),
               parseNumber(parts[2], true, spec)};
}

std::pair<std::string, Pose2> parseViewSpec(const std::string& spec) {
  const auto colon = spec.rfind(':');
  const auto usage = [&]() {
    return InputError("--view '" + spec + "': expected IMAGE:x,y,yaw, the robot's pose in the world when the image "
                      "was taken (metres, radians or e.g. 90deg), e.g. shot1.png:1.0,0.5,0.0");
  };
  if (colon == std::string::npos || colon == 0) throw usage();
  const auto pose = parsePoseText(spec.substr(colon + 1), spec);
  if (!pose) throw usage();
  return {spec.substr(0, colon), *pose};
}

}  // namespace cp::calib
