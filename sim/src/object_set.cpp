#include "sim/object_set.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/angles.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"

namespace cp::sim {

namespace {

// Polygons of Box2D have at most 8 vertices (b2_maxPolygonVertices).
constexpr std::size_t kMaxPolygonVertices = 8;
// Smallest part dimension: Box2D keeps a 1 cm skin around polygons, which the
// world subtracts again, so a part thinner than 3 cm cannot be represented.
constexpr double kMinPartSize = 0.03;

bool insideConvex(const std::vector<Vec2>& v, const Vec2& p) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    if (cross2(b - a, p - a) < 0.0) return false;
  }
  return true;
}

double signedArea(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) a += cross2(v[i], v[(i + 1) % v.size()]);
  return 0.5 * a;
}

// Smallest enclosing circle of a point set (incremental, exact for points).
struct Circle {
  Vec2 c = Vec2::Zero();
  double r = 0.0;
  bool contains(const Vec2& p) const { return (p - c).norm() <= r + 1e-12; }
};

Circle circleFrom2(const Vec2& a, const Vec2& b) { return {0.5 * (a + b), 0.5 * (a - b).norm()}; }

Circle circleFrom3(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * cross2(ab, ac);
  if (std::abs(d) < 1e-15) {  // collinear: the widest pair
    Circle best = circleFrom2(a, b);
    for (const Circle& k : {circleFrom2(a, c), circleFrom2(b, c)})
      if (k.r > best.r) best = k;
    return best;
  }
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  const Vec2 o(( ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
  return {a + o, o.norm()};
}

Circle minimalEnclosingCircle(const std::vector<Vec2>& pts) {
  Circle c;
  if (pts.empty()) return c;
  c = {pts[0], 0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (c.contains(pts[i])) continue;
    c = {pts[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (c.contains(pts[j])) continue;
      c = circleFrom2(pts[i], pts[j]);
      for (std::size_t k = 0; k < j; ++k)
        if (!c.contains(pts[k])) c = circleFrom3(pts[i], pts[j], pts[k]);
    }
  }
  return c;
}

// The ranges of an object's numbers, declared once here: far beyond any
// object a Robotino pushes, they keep a typo such as 1e308 out of the physics.
constexpr double kMaxExtent = 10.0;    // m, any coordinate, length or radius of the footprint
constexpr double kMaxMass = 1000.0;    // kg
constexpr double kMaxHeight = 5.0;     // m
constexpr double kMaxFriction = 10.0;  // Coulomb coefficients
constexpr double kMaxPatchScale = 100.0;
constexpr double kMaxYaw = 10.0;       // rad

Vec2 readVec2(const YamlReader& r, const std::string& key) {
  const auto v = r.get<std::vector<double>>(key);
  if (v.size() != 2 || !(std::abs(v[0]) <= kMaxExtent) || !(std::abs(v[1]) <= kMaxExtent))
    r.fail(key, "must be [x, y] (two numbers within +-" + std::to_string(static_cast<int>(kMaxExtent)) + " m)");
  return {v[0], v[1]};
}

Vec2 readVec2(const YamlReader& r, const std::string& key, const Vec2& fallback) {
  return r.has(key) ? readVec2(r, key) : fallback;
}

/// A number in (0, hi].
double readPositive(const YamlReader& r, const std::string& key, double hi) {
  const double v = r.get<double>(key);
  if (!(v > 0.0 && v <= hi)) {
    std::ostringstream os;
    os << "must be in (0, " << hi << "] (got " << v << ")";
    r.fail(key, os.str());
  }
  return v;
}

double readPositive(const YamlReader& r, const std::string& key, double hi, double fallback) {
  return r.has(key) ? readPositive(r, key, hi) : fallback;
}

ObjectPart readPart(const YamlReader& r) {
  const int kinds = int(r.has("circle")) + int(r.has("box")) + int(r.has("polygon"));
  if (kinds != 1) r.fail("circle|box|polygon", "a shape part needs exactly one of these keys");
  if (r.has("circle")) {
    const YamlReader c = r.child("circle");
    return makeCirclePart(readPositive(c, "radius", kMaxExtent), readVec2(c, "centre", Vec2::Zero()));
  }
  if (r.has("box")) {
    const YamlReader b = r.child("box");
    const Vec2 size = readVec2(b, "size");
    if (!(size.x() > 0.0) || !(size.y() > 0.0)) b.fail("size", "must be two lengths > 0");
    return makeBoxPart(size.x(), size.y(), readVec2(b, "centre", Vec2::Zero()), b.number("yaw", 0.0, -kMaxYaw, kMaxYaw));
  }
  ObjectPart p;
  p.kind = ObjectPart::Kind::Polygon;
  const auto verts = r.get<std::vector<std::vector<double>>>("polygon");
  for (std::size_t i = 0; i < verts.size(); ++i) {
    if (verts[i].size() != 2 || !(std::abs(verts[i][0]) <= kMaxExtent) || !(std::abs(verts[i][1]) <= kMaxExtent))
      r.fail("polygon[" + std::to_string(i) + "]", "must be [x, y] within +-10 m");
    p.vertices.emplace_back(verts[i][0], verts[i][1]);
  }
  return p;
}

std::array<std::uint8_t, 3> readColour(const YamlReader& r, const std::string& key) {
  const auto v = r.get<std::vector<int>>(key);
  if (v.size() != 3) r.fail(key, "must be [r, g, b]");
  std::array<std::uint8_t, 3> c{};
  for (int i = 0; i < 3; ++i) {
    if (v[i] < 0 || v[i] > 255) r.fail(key, "components must be in 0..255");
    c[i] = static_cast<std::uint8_t>(v[i]);
  }
  return c;
}

ObjectSpec readObject(const YamlReader& r) {
  ObjectSpec s;
  s.name = r.get<std::string>("name");
  if (s.name.empty()) r.fail("name", "must not be empty");
  s.description = r.get<std::string>("description", "");
  s.mass = readPositive(r, "mass", kMaxMass);
  s.height = readPositive(r, "height", kMaxHeight);
  s.com_offset = readVec2(r, "com_offset", Vec2::Zero());
  s.contact_friction = r.number("contact_friction", s.contact_friction, 0.0, kMaxFriction);
  if (r.has("colour")) s.colour_rgb = readColour(r, "colour");
  for (const YamlReader& part : r.sequence("shape")) s.parts.push_back(readPart(part));
  if (s.parts.empty()) r.fail("shape", "needs at least one part");
  const YamlReader f = r.childOrEmpty("friction");
  s.friction.coefficient = readPositive(f, "coefficient", kMaxFriction, s.friction.coefficient);
  s.friction.easy_axis_ratio = readPositive(f, "easy_axis_ratio", 1.0, 1.0);
  if (s.friction.easy_axis_ratio > 1.0) f.fail("easy_axis_ratio", "must be in (0, 1]");
  s.friction.easy_axis_yaw = f.number("easy_axis_yaw", 0.0, -kMaxYaw, kMaxYaw);
  s.friction.support_spacing = readPositive(f, "support_spacing", kMaxExtent, s.friction.support_spacing);
  if (f.has("patches")) {
    for (const YamlReader& p : f.sequence("patches")) {
      FrictionPatch patch;
      patch.centre = readVec2(p, "centre");
      patch.radius = readPositive(p, "radius", kMaxExtent);
      patch.scale = readPositive(p, "scale", kMaxPatchScale);
      s.friction.patches.push_back(patch);
    }
  }
  return s;
}

}  // namespace

ObjectPart makeBoxPart(double length_x, double width_y, const Vec2& centre, double yaw) {
  ObjectPart p;
  p.kind = ObjectPart::Kind::Polygon;
  const Pose2 frame{centre.x(), centre.y(), yaw};
  const double hx = 0.5 * length_x, hy = 0.5 * width_y;
  for (const Vec2& c : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)})
    p.vertices.push_back(frame.transformToWorld(c));
  return p;
}

ObjectPart makeCirclePart(double radius, const Vec2& centre) {
  ObjectPart p;
  p.kind = ObjectPart::Kind::Circle;
  p.radius = radius;
  p.centre = centre;
  return p;
}

bool ObjectSpec::contains(const Vec2& p) const {
  for (const ObjectPart& part : parts) {
    if (part.kind == ObjectPart::Kind::Circle) {
      if ((p - part.centre).norm() <= part.radius) return true;
    } else if (insideConvex(part.vertices, p)) {
      return true;
    }
  }
  return false;
}

double ObjectSpec::area() const {
  // Sampled on a fine grid over the bounding box, so overlapping parts count once.
  Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const ObjectPart& part : parts) {
    if (part.kind == ObjectPart::Kind::Circle) {
      lo = lo.cwiseMin(part.centre - Vec2::Constant(part.radius));
      hi = hi.cwiseMax(part.centre + Vec2::Constant(part.radius));
    } else {
      for (const Vec2& v : part.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
  }
  constexpr int kN = 200;
  const Vec2 step = (hi - lo) / kN;
  int inside = 0;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j)
      if (contains(lo + Vec2((i + 0.5) * step.x(), (j + 0.5) * step.y()))) ++inside;
  return inside * step.x() * step.y();
}

void finalizeObjectSpec(ObjectSpec& s, const std::string& where) {
  auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (s.name.empty()) fail("name: must not be empty");
  if (!(s.mass > 0.0) || !std::isfinite(s.mass)) fail("mass: must be > 0");
  if (!(s.height > 0.0) || !std::isfinite(s.height)) fail("height: must be > 0");
  if (s.parts.empty()) fail("shape: needs at least one part");
  std::vector<Vec2> outline;
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    ObjectPart& p = s.parts[i];
    const std::string key = "shape[" + std::to_string(i) + "]";
    if (p.kind == ObjectPart::Kind::Circle) {
      if (!(p.radius >= 0.5 * kMinPartSize) || !std::isfinite(p.radius))
        fail(key + ": circle radius must be >= " + std::to_string(0.5 * kMinPartSize) + " m");
      for (int k = 0; k < 64; ++k) {
        const double a = 2.0 * kPi * k / 64;
        outline.push_back(p.centre + p.radius * Vec2(std::cos(a), std::sin(a)));
      }
      continue;
    }
    if (p.vertices.size() < 3 || p.vertices.size() > kMaxPolygonVertices)
      fail(key + ": a polygon needs 3 to 8 vertices (split larger or concave shapes into parts)");
    for (const Vec2& v : p.vertices)
      if (!isFinite(v)) fail(key + ": vertex is not finite");
    if (signedArea(p.vertices) < 0.0) std::reverse(p.vertices.begin(), p.vertices.end());
    const std::size_t n = p.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& a = p.vertices[k];
      const Vec2& b = p.vertices[(k + 1) % n];
      const Vec2& c = p.vertices[(k + 2) % n];
      if (cross2(b - a, c - b) <= 1e-12)
        fail(key + ": polygon is not strictly convex at vertex " + std::to_string((k + 1) % n) +
             " (split a concave shape into convex parts)");
    }
    // Thinnest width: the smallest over edges of the largest distance of any vertex from that edge.
    double min_width = 1e9;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 e = (p.vertices[(k + 1) % n] - p.vertices[k]).normalized();
      double w = 0.0;
      for (const Vec2& v : p.vertices) w = std::max(w, std::abs(cross2(e, v - p.vertices[k])));
      min_width = std::min(min_width, w);
    }
    if (min_width < kMinPartSize) fail(key + ": polygon is thinner than " + std::to_string(kMinPartSize) + " m");
    outline.insert(outline.end(), p.vertices.begin(), p.vertices.end());
  }
  if (!isFinite(s.com_offset) || !s.contains(s.com_offset)) fail("com_offset: must lie inside the footprint");
  const FrictionModel& f = s.friction;
  if (!(f.coefficient > 0.0) || !std::isfinite(f.coefficient)) fail("friction.coefficient: must be > 0");
  if (!(f.easy_axis_ratio > 0.0 && f.easy_axis_ratio <= 1.0)) fail("friction.easy_axis_ratio: must be in (0, 1]");
  if (!std::isfinite(f.easy_axis_yaw)) fail("friction.easy_axis_yaw: must be finite");
  if (!(f.support_spacing >= 0.005) || !std::isfinite(f.support_spacing))
    fail("friction.support_spacing: must be >= 0.005 m");
  for (std::size_t i = 0; i < f.patches.size(); ++i)
    if (!(f.patches[i].radius > 0.0) || !(f.patches[i].scale > 0.0) || !isFinite(f.patches[i].centre))
      fail("friction.patches[" + std::to_string(i) + "]: radius and scale must be > 0");
  if (!(s.contact_friction >= 0.0) || !std::isfinite(s.contact_friction)) fail("contact_friction: must be >= 0");

  const Circle c = minimalEnclosingCircle(outline);
  s.bounding_centre = c.c;
  // Exact radius (circle parts were sampled): farthest point of every part.
  double r = 0.0;
  for (const ObjectPart& p : s.parts) {
    if (p.kind == ObjectPart::Kind::Circle)
      r = std::max(r, (p.centre - c.c).norm() + p.radius);
    else
      for (const Vec2& v : p.vertices) r = std::max(r, (v - c.c).norm());
  }
  s.bounding_radius = r;
}

std::vector<ObjectSpec> loadObjectSet(const std::filesystem::path& yaml) {
  const YamlReader root = YamlReader::fromFile(yaml);
  std::vector<ObjectSpec> out;
  std::set<std::string> names;
  const auto entries = root.sequence("objects");
  if (entries.empty()) root.fail("objects", "must list at least one object");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    ObjectSpec s = readObject(entries[i]);
    const std::string where = yaml.string() + ": objects[" + std::to_string(i) + "] (" + s.name + ")";
    finalizeObjectSpec(s, where);
    if (!names.insert(s.name).second) entries[i].fail("name", "duplicate object name '" + s.name + "'");
    out.push_back(std::move(s));
  }
  return out;
}

const ObjectSpec& findObject(const std::vector<ObjectSpec>& objects, const std::string& name) {
  for (const ObjectSpec& o : objects)
    if (o.name == name) return o;
  std::ostringstream msg;
  msg << "unknown object '" << name << "'; valid names:";
  for (const ObjectSpec& o : objects) msg << " " << o.name;
  throw InputError(msg.str());
}

std::filesystem::path defaultObjectSetPath(const std::filesystem::path& source_dir) {
  return source_dir / "data" / "objects.yaml";
}

}  // namespace cp::sim
