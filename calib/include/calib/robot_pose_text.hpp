#pragma once
// The robot poses an operator types for `calibrate on-robot`: "x,y,yaw"
// (metres; the yaw in radians or with a "deg" suffix) and --view
// "IMAGE:x,y,yaw". Messages quote the whole text given (`spec`).
#include <optional>
#include <string>
#include <utility>

#include "core/geometry.hpp"

namespace cp::calib {

/// x,y,yaw; nullopt when the text is not three comma-separated fields;
/// InputError "--view '<spec>': '<field>' is not a number" on a bad field.
std::optional<Pose2> parsePoseText(const std::string& text, const std::string& spec);

/// IMAGE:x,y,yaw, split at the last ':' so the image path may hold colons;
/// InputError naming --view and the expected form otherwise.
std::pair<std::string, Pose2> parseViewSpec(const std::string& spec);

}  // namespace cp::calib
