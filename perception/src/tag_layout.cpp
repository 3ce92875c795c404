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

double readPositive(const YamlReader& r, const std::string& key) {
  const double v = r.get<double>(key);
  if (!(v > 0.0) || !std::isfinite(v)) r.fail(key, "must be > 0 (got " + std::to_string(v) + ")");
  return v;
}

double readFinite(const YamlReader& r, const std::string& key, double fallback) {
  const double v = r.get<double>(key, fallback);
  if (!std::isfinite(v)) r.fail(key, "must be a finite number");
  return v;
}

TagMount readMount(const YamlReader& r) {
  TagMount m;
  m.id = readId(r);
  m.size = readPositive(r, "size");
  m.height = r.get<double>("height", 0.0);
  if (!(m.height >= 0.0) || !std::isfinite(m.height)) r.fail("height", "must be >= 0");
  m.yaw_offset = readFinite(r, "yaw_offset", 0.0);
  if (r.has("offset")) {
    const auto v = r.get<std::vector<double>>("offset");
    if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1])) r.fail("offset", "expected [x, y]");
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
      t.size = readPositive(a, "size");
      t.x = a.get<double>("x");
      t.y = a.get<double>("y");
      t.yaw = a.get<double>("yaw", 0.0);
      if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.yaw)) a.fail("x", "pose must be finite");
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
      m.size = readPositive(f, "size");
      // Object frame: within a few metres of the bounding-circle centre, the
      // tag's centre above the floor by at least half its edge.
      const double x = f.number("x", 0.0, -5.0, 5.0);
      const double y = f.number("y", 0.0, -5.0, 5.0);
      if (!f.has("z")) f.fail("z", "missing (height of the tag's centre above the floor)");
      const double z = f.number("z", 0.0, 0.5 * m.size, 5.0);
      const double yaw = f.number("yaw", 0.0, -10.0, 10.0);
      m.T_parent_tag = uprightTag(x, y, z, yaw);
      if (!ids.insert(m.id).second) f.fail("id", "tag id " + std::to_string(m.id) + " is used twice");
      layout.object_faces.push_back(m);
    }
  }
  return layout;
}

}  // namespace cp::perception
