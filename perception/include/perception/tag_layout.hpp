#pragma once
// The scene's `tags:` mapping (INTERFACES.md): which tag sits where.
//
// Tag geometry convention (INTERFACES.md): a tag's top is the top edge of
// its image as libapriltag draws it; a tag lying face up with yaw 0 has its
// top edge towards world +x and its right edge towards world -y.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/geometry.hpp"

namespace cp::perception {

/// A tag mounted face up on a body (the robot or the object).
struct TagMount {
  int id = -1;
  double size = 0;    ///< black border edge, metres
  double height = 0;  ///< height of the tag plane above the floor, metres
  /// Body heading relative to the tag's top direction:
  /// body_yaw = tag_top_yaw + yaw_offset (radians). 0 = top towards the front.
  double yaw_offset = 0;
  /// The tag's centre in the body frame (metres): body centre =
  /// tag centre - R(body_yaw) * offset. Zero = centred over the body.
  cp::Vec2 offset = cp::Vec2::Zero();
};

/// A tag lying on the floor at a known world pose.
struct AnchorTag {
  int id = -1;
  double size = 0;
  double x = 0, y = 0, yaw = 0;
};

struct TagLayout {
  std::string family = "tag36h11";
  TagMount robot, object;
  std::vector<AnchorTag> anchors;

  /// The anchor with this id, or nullptr.
  const AnchorTag* findAnchor(int id) const;
};

/// Reads a `tags:` mapping. Robot and object are required ({id, size,
/// height}; yaw_offset and offset optional), anchors optional. Throws
/// cp::InputError naming file and key on a missing or bad value, an unknown
/// family, or an id used twice.
TagLayout loadTagLayout(const cp::YamlReader& tags);

}  // namespace cp::perception
