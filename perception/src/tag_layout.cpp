#include "perception/tag_layout.hpp"

#include <cmath>
#include <set>

#include "core/angles.hpp"
#include "perception/tag_family.hpp"

namespace cp::perception {
namespace {

int readId(const YamlReader& r) {
  const int id = r.get<int>("id");
  if (id < 0) r.fail("id", "must be >= 0 (got " + std::to_string(id) + ")");
  return id;
}

// The ranges of the layout's numbers, each declared once here.
// m, a tag's black border: a 1 cm tag is ~2 px at 1 m for our cameras, and
// a 2 m one fits no wall of a room.
constexpr double kMinTagSize = 0.01, kMaxTagSize = 2.0;
// m, an anchor's x and y in the world frame (the map's): a room, not a city.
constexpr double kMaxAnchorCoord = 1e3;
// rad, any yaw (a few turns either way, as written by hand).
constexpr double kMaxYaw = 10.0;
// m, a mounted tag above the floor and its offset from the body's centre.
constexpr double kMaxMountHeight = 5.0, kMaxMountOffset = 5.0;

double readSize(const YamlReader& r) { return r.number("size", kMinTagSize, kMaxTagSize); }

TagMount readMount(const YamlReader& r) {
  TagMount m;
  m.id = readId(r);
  m.size = readSize(r);
  m.height = r.number("height", 0.0, 0.0, kMaxMountHeight);
  m.yaw_offset = r.number("yaw_offset", 0.0, -kMaxYaw, kMaxYaw);
  if (r.has("offset")) {
    const auto v = r.pair("offset", -kMaxMountOffset, kMaxMountOffset);
    m.offset = {v[0], v[1]};
  }
  return m;
}

}  // namespace

cp::Pose2 TagMount::bodyPoseFromTag(const cp::Vec2& tag_centre, double tag_top_yaw) const {
  cp::Pose2 body;
  body.yaw = wrapAngle(tag_top_yaw - yaw_offset);
  const cp::Vec2 centre = tag_centre - body.rotateToWorld(offset);
  body.x = centre.x();
  body.y = centre.y();
  return body;
}

Eigen::Isometry3d AnchorTag::pose() const {
  return mount == Mount::Wall ? uprightTag(x, y, z, yaw) : faceUpTag(x, y, 0.0, yaw);
}

const TagMount3d* TagLayout::findObjectFace(int id) const {
  for (const auto& f : object_faces)
    if (f.id == id) return &f;
  return nullptr;
}

const AnchorTag* TagLayout::findAnchor(int id) const {
  for (const auto& a : anchors)
    if (a.id == id) return &a;
  return nullptr;
}

TagLayout loadTagLayout(const YamlReader& tags) {
  TagLayout layout;
  layout.family = tags.get<std::string>("family", "tag36h11");
  bool known = false;
  for (const auto& f : tagFamilyNames()) known = known || f == layout.family;
  if (!known) tags.fail("family", "unknown tag family '" + layout.family + "'");
  layout.robot = readMount(tags.child("robot"));
  layout.object = readMount(tags.child("object"));
  std::set<int> ids{layout.robot.id};
  if (!ids.insert(layout.object.id).second) tags.fail("object.id", "same id as the robot's tag");
  if (tags.has("anchors")) {
    for (const YamlReader& a : tags.sequence("anchors")) {
      AnchorTag t;
      t.id = readId(a);
      t.size = readSize(a);
      t.x = a.number("x", -kMaxAnchorCoord, kMaxAnchorCoord);
      t.y = a.number("y", -kMaxAnchorCoord, kMaxAnchorCoord);
      t.yaw = a.number("yaw", 0.0, -kMaxYaw, kMaxYaw);
      const std::string mount = a.get<std::string>("mount", "floor");
      if (mount == "wall") {
        t.mount = AnchorTag::Mount::Wall;
        // Its centre must stand above the floor by at least half its edge.
        t.z = a.number("z", 0.5 * t.size, 0.5 * t.size, 10.0);
      } else if (mount == "floor") {
        if (a.has("z")) a.fail("z", "only for mount: wall (a floor anchor lies at z = 0)");
      } else {
        a.fail("mount", "must be floor or wall (got '" + mount + "')");
      }
      if (!ids.insert(t.id).second) a.fail("id", "tag id " + std::to_string(t.id) + " is used twice");
      layout.anchors.push_back(t);
    }
  }
  if (tags.has("object_faces")) {
    for (const YamlReader& f : tags.sequence("object_faces")) {
      TagMount3d m;
      m.id = readId(f);
      m.size = readSize(f);
      // Object frame: within a few metres of the bounding-circle centre, the
      // tag's centre above the floor by at least half its edge.
      const double x = f.number("x", 0.0, -5.0, 5.0);
      const double y = f.number("y", 0.0, -5.0, 5.0);
      if (!f.has("z")) f.fail("z", "missing (height of the tag's centre above the floor)");
      const double z = f.number("z", 0.0, 0.5 * m.size, 5.0);
      const double yaw = f.number("yaw", 0.0, -kMaxYaw, kMaxYaw);
      m.T_parent_tag = uprightTag(x, y, z, yaw);
      if (!ids.insert(m.id).second) f.fail("id", "tag id " + std::to_string(m.id) + " is used twice");
      layout.object_faces.push_back(m);
    }
  }
  return layout;
}

}  // namespace cp::perception
