#pragma once
// The scene's `tags:` mapping (docs/formats.md): which tag sits where.
//
// Tag geometry convention (docs/formats.md, "Tag mounting"): a tag's top is the top edge of
// its image as libapriltag draws it; a tag lying face up with yaw 0 has its
// top edge towards world +x and its right edge towards world -y.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/config.hpp"
#include "core/geometry.hpp"
#include "core/tag_mount.hpp"

namespace cp::perception {

/// A tag mounted face up on a body (the robot or the object). (offset,
/// yaw_offset) is the tag's pose in the body frame, as the simulator's
/// renderer mounts it: tag centre = body centre + R(body_yaw) * offset, tag top
/// direction = body_yaw + yaw_offset. So the body's yaw is the tag's top
/// direction corrected by the offset: body_yaw = tag_top_yaw - yaw_offset.
struct TagMount {
  int id = -1;
  double size = 0;        ///< black border edge, metres
  double height = 0;      ///< height of the tag plane above the floor, metres
  double yaw_offset = 0;  ///< radians; 0 = the tag's top towards the body's front (+x)
  cp::Vec2 offset = cp::Vec2::Zero();  ///< metres, the tag centre in the body frame; 0 = centred

  /// The body's planar pose from the tag's centre and top direction (world).
  cp::Pose2 bodyPoseFromTag(const cp::Vec2& tag_centre, double tag_top_yaw) const;
};

/// A tag at a known world pose: lying face up on the floor (its top towards
/// `yaw`), or upright on a wall or furniture with its centre `z` above the
/// floor, its face looking along `yaw` and its top edge up (core/tag_mount.hpp).
struct AnchorTag {
  enum class Mount { Floor, Wall };
  int id = -1;
  double size = 0;
  double x = 0, y = 0, yaw = 0;
  Mount mount = Mount::Floor;
  double z = 0;  ///< wall: height of the tag's centre above the floor

  /// T_world_tag.
  Eigen::Isometry3d pose() const;
};

struct TagLayout {
  std::string family = "tag36h11";
  TagMount robot, object;
  /// Upright tags on the object's sides, T_object_tag in the object frame
  /// (origin at its bounding-circle centre on the floor, x along its yaw),
  /// for a camera on the robot: `tags.object_faces`.
  std::vector<TagMount3d> object_faces;
  std::vector<AnchorTag> anchors;

  /// The object face tag with this id, or nullptr.
  const TagMount3d* findObjectFace(int id) const;

  /// The anchor with this id, or nullptr.
  const AnchorTag* findAnchor(int id) const;
};

/// Reads a `tags:` mapping. Robot and object are required ({id, size,
/// height}; yaw_offset and offset optional), anchors ({id, size, x, y, yaw,
/// mount: floor | wall, z}) and object_faces ({id, size, x, y, z, yaw})
/// optional. Throws
/// cp::InputError naming file and key on a missing or bad value, an unknown
/// family, or an id used twice.
TagLayout loadTagLayout(const cp::YamlReader& tags);

}  // namespace cp::perception
