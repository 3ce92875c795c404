#include "sim/random_objects.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/object_class.hpp"
#include "sim/object_movability.hpp"
#include "sim/random.hpp"

namespace cp::sim {

namespace {

// Attempts before giving up on one object: with the documented ranges a
// shape is accepted within a few draws and the properties almost always at
// once, so reaching this is a bug, not bad luck.
constexpr int kMaxAttempts = 10000;

// Rounding of the drawn values, so that objects.yaml reads like a hand-written
// file: lengths to 0.1 mm, masses, coefficients and angles to 1e-3.
// (+ 0.0 turns a rounded -0 into 0, which the file then shows as 0.)
double roundTo(double v, double per_unit) { return std::round(v * per_unit) / per_unit + 0.0; }
double len(double v) { return roundTo(v, 1e4); }
double milli(double v) { return roundTo(v, 1e3); }
Vec2 len(const Vec2& v) { return {len(v.x()), len(v.y())}; }

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }
double uniform(Rng& rng, Range r) { return uniform(rng, r.lo, r.hi); }
double logUniform(Rng& rng, Range r) { return std::exp(uniform(rng, std::log(r.lo), std::log(r.hi))); }
int uniformInt(Rng& rng, int lo, int hi) {  // inclusive
  return std::min(hi, lo + static_cast<int>(rng.uniform() * (hi - lo + 1)));
}

// A part before scaling: an axis-aligned box by its corners, a circle, or
// a convex polygon (counter-clockwise).
struct RawPart {
  ObjectPart::Kind kind = ObjectPart::Kind::Polygon;
  bool box = false;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // box corners
  Vec2 centre = Vec2::Zero();                 // circle
  double radius = 0.0;
  std::vector<Vec2> vertices;                 // polygon
};

RawPart rawBox(double x0, double y0, double x1, double y1) {
  RawPart p;
  p.box = true;
  p.lo = {std::min(x0, x1), std::min(y0, y1)};
  p.hi = {std::max(x0, x1), std::max(y0, y1)};
  return p;
}

struct RawShape {
  std::vector<RawPart> parts;
  const char* kind = "";  // for the name: circle, box, polygon<sides>, L, T, U
  int sides = 0;          // polygon
};

std::string kindOf(const RawShape& raw) {
  std::ostringstream o;
  o << raw.kind;
  if (raw.sides > 0) o << raw.sides;
  return o.str();
}

// Nominal shapes (the longest dimension about 1); scaled to the drawn
// bounding radius afterwards.
RawShape drawRawShape(Rng& rng, RandomShape cls) {
  RawShape s;
  switch (cls) {
    case RandomShape::Circle: {
      RawPart c;
      c.kind = ObjectPart::Kind::Circle;
      c.radius = 1.0;
      s.parts.push_back(c);
      s.kind = "circle";
      break;
    }
    case RandomShape::Box: {
      const double aspect = uniform(rng, 0.2, 1.0);  // short side / long side
      s.parts.push_back(rawBox(-0.5, -0.5 * aspect, 0.5, 0.5 * aspect));
      s.kind = "box";
      break;
    }
    case RandomShape::Polygon: {
      // Vertices on an ellipse (always in convex position): n directions
      // evenly spaced from a random phase, each jittered by up to 30 % of
      // the spacing; the ellipse's minor / major axis uniform in [0.5, 1].
      const int n = uniformInt(rng, int(kRandomPolygonSides.lo), int(kRandomPolygonSides.hi));
      const double phase = uniform(rng, 0.0, 2.0 * kPi);
      const double squash = uniform(rng, 0.5, 1.0);
      const double spacing = 2.0 * kPi / n;
      RawPart p;
      for (int k = 0; k < n; ++k) {
        const double a = phase + spacing * (k + uniform(rng, -0.3, 0.3));
        p.vertices.emplace_back(std::cos(a), squash * std::sin(a));
      }
      s.parts.push_back(p);
      s.kind = "polygon";
      s.sides = n;
      break;
    }
    case RandomShape::Union: {
      // L, T or U of axis-aligned boxes (two, two, three parts) that overlap
      // where they join; arm thicknesses 0.2-0.4 (U: 0.2-0.35) of the long
      // side, the other arms 0.3-0.8 beyond the first's thickness, so the
      // footprint is always concave.
      const int which = uniformInt(rng, 0, 2);
      const double t1 = uniform(rng, 0.2, 0.4);
      if (which == 0) {
        const double t2 = uniform(rng, 0.2, 0.4);
        const double b = t1 + uniform(rng, 0.3, 0.8);
        const double flip = rng.bernoulli(0.5) ? -1.0 : 1.0;  // the L or its mirror image
        s.parts.push_back(rawBox(0.0, 0.0, 1.0, flip * t1));
        s.parts.push_back(rawBox(0.0, 0.0, t2, flip * b));
        s.kind = "L";
      } else if (which == 1) {
        const double t2 = uniform(rng, 0.2, 0.4);
        const double stem = uniform(rng, 0.3, 0.8);
        s.parts.push_back(rawBox(-0.5, 0.0, 0.5, t1));
        s.parts.push_back(rawBox(-0.5 * t2, -stem, 0.5 * t2, t1));
        s.kind = "T";
      } else {
        const double t2 = uniform(rng, 0.2, 0.35), t3 = uniform(rng, 0.2, 0.35);
        const double h = t1 + uniform(rng, 0.3, 0.8);
        s.parts.push_back(rawBox(0.0, 0.0, 1.0, t1));
        s.parts.push_back(rawBox(0.0, 0.0, t2, h));
        s.parts.push_back(rawBox(1.0 - t3, 0.0, 1.0, h));
        s.kind = "U";
      }
      break;
    }
  }
  return s;
}

ObjectPart toPart(const RawPart& r) {
  ObjectPart p;
  p.kind = r.kind;
  p.centre = r.centre;
  p.radius = r.radius;
  p.vertices = r.vertices;
  if (r.box) p = makeBoxPart(r.hi.x() - r.lo.x(), r.hi.y() - r.lo.y(), 0.5 * (r.lo + r.hi));
  return p;
}

// The raw shape moved so its bounding circle is centred on the body origin
// and scaled to `radius`, every length rounded to 0.1 mm.
std::vector<ObjectPart> scaleShape(const RawShape& raw, double radius) {
  ObjectSpec probe;
  probe.name = "probe";
  for (const RawPart& r : raw.parts) probe.parts.push_back(toPart(r));
  // The loader wants a centre of mass inside the footprint: the first part's middle.
  const RawPart& first = raw.parts.front();
  probe.com_offset = first.box ? Vec2(0.5 * (first.lo + first.hi)) : first.centre;
  if (!first.box && first.kind == ObjectPart::Kind::Polygon) {
    probe.com_offset = Vec2::Zero();
    for (const Vec2& v : first.vertices) probe.com_offset += v / double(first.vertices.size());
  }
  // The nominal shape is ~1 m: nothing in it is too thin for the format.
  finalizeObjectSpec(probe, "random object (nominal shape)");
  const double k = radius / probe.bounding_radius;
  const Vec2 c = probe.bounding_centre;
  std::vector<ObjectPart> parts;
  for (const RawPart& r : raw.parts) {
    if (r.box) {
      const Vec2 size = len(Vec2(k * (r.hi - r.lo)));
      parts.push_back(makeBoxPart(size.x(), size.y(), len(Vec2(k * (0.5 * (r.lo + r.hi) - c)))));
    } else if (r.kind == ObjectPart::Kind::Circle) {
      parts.push_back(makeCirclePart(len(k * r.radius), len(Vec2(k * (r.centre - c)))));
    } else {
      ObjectPart p;
      p.kind = ObjectPart::Kind::Polygon;
      for (const Vec2& v : r.vertices) p.vertices.push_back(len(Vec2(k * (v - c))));
      parts.push_back(p);
    }
  }
  return parts;
}

// The thinnest width of a convex polygon and its shortest edge.
void polygonWidths(const std::vector<Vec2>& v, double& thinnest, double& shortest_edge) {
  thinnest = shortest_edge = 1e9;
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 e = v[(k + 1) % n] - v[k];
    shortest_edge = std::min(shortest_edge, e.norm());
    const Vec2 u = e.normalized();
    double w = 0.0;
    for (const Vec2& q : v) w = std::max(w, std::abs(cross2(u, q - v[k])));
    thinnest = std::min(thinnest, w);
  }
}

// True when the scaled shape is one the world represents faithfully.
bool shapeAcceptable(ObjectSpec& spec, RandomShape cls) {
  for (const ObjectPart& p : spec.parts) {
    if (p.kind == ObjectPart::Kind::Circle) {
      if (2.0 * p.radius < kRandomMinPartWidth) return false;
      continue;
    }
    double thinnest = 0.0, shortest = 0.0;
    polygonWidths(p.vertices, thinnest, shortest);
    if (thinnest < kRandomMinPartWidth || shortest < 0.01) return false;
  }
  try {
    finalizeObjectSpec(spec, "random object");
  } catch (const InputError&) {
    return false;  // rounding made a polygon not strictly convex
  }
  if (spec.bounding_radius < kRandomBoundingRadius.lo || spec.bounding_radius > kRandomBoundingRadius.hi)
    return false;
  // A polygon drawn as a near-rectangle would be reported as a box.
  const ShapeClass seen = shapeClassOf(spec);
  const ShapeClass want = cls == RandomShape::Circle  ? ShapeClass::Circle
                          : cls == RandomShape::Box   ? ShapeClass::Box
                          : cls == RandomShape::Union ? ShapeClass::Union
                                                      : ShapeClass::Polygon;
  return seen == want;
}

// Area centroid of the footprint (a 200 x 200 grid over its bounding box,
// so overlapping parts count once).
Vec2 footprintCentroid(const ObjectSpec& spec) {
  const double r = spec.bounding_radius;
  const Vec2 lo = spec.bounding_centre - Vec2::Constant(r);
  constexpr int kN = 200;
  const double step = 2.0 * r / kN;
  Vec2 sum = Vec2::Zero();
  int inside = 0;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      const Vec2 p = lo + Vec2((i + 0.5) * step, (j + 0.5) * step);
      if (spec.contains(p)) {
        sum += p;
        ++inside;
      }
    }
  return inside > 0 ? Vec2(sum / inside) : spec.bounding_centre;
}

// How far the footprint reaches from `from` in direction `u` (its support function).
double halfExtent(const ObjectSpec& spec, const Vec2& from, const Vec2& u) {
  double h = 0.0;
  for (const ObjectPart& p : spec.parts) {
    if (p.kind == ObjectPart::Kind::Circle)
      h = std::max(h, (p.centre - from).dot(u) + p.radius);
    else
      for (const Vec2& v : p.vertices) h = std::max(h, (v - from).dot(u));
  }
  return h;
}

// A point drawn uniformly over the footprint (rejection in the bounding box).
Vec2 pointInside(Rng& rng, const ObjectSpec& spec) {
  const double r = spec.bounding_radius;
  for (int i = 0; i < kMaxAttempts; ++i) {
    const Vec2 p = len(Vec2(spec.bounding_centre + Vec2(uniform(rng, -r, r), uniform(rng, -r, r))));
    if (spec.contains(p)) return p;
  }
  throw std::runtime_error("random objects: no point found inside a footprint");
}

// Mass, centre of mass, friction, patches, anisotropy, contact, looks. False
// when the centre of mass drawn lies outside the footprint (the notch of an
// L): the caller draws again.
bool drawProperties(Rng& rng, ObjectSpec& s) {
  s.mass = milli(logUniform(rng, kRandomMass));
  // Centre of mass: from the footprint's centroid, a uniform direction and
  // a uniform share of the half-extent in that direction.
  const Vec2 centroid = footprintCentroid(s);
  const double dir = uniform(rng, 0.0, 2.0 * kPi);
  const Vec2 u(std::cos(dir), std::sin(dir));
  const double share = uniform(rng, 0.0, kRandomComFraction);
  s.com_offset = len(Vec2(centroid + share * halfExtent(s, centroid, u) * u));
  if (!s.contains(s.com_offset)) return false;
  FrictionModel& f = s.friction;
  f.coefficient = milli(uniform(rng, kRandomFloorFriction));
  f.patches.clear();
  const int patches = uniformInt(rng, 0, kRandomMaxPatches);
  for (int i = 0; i < patches; ++i) {
    FrictionPatch p;
    p.centre = pointInside(rng, s);
    p.radius = len(uniform(rng, kRandomPatchRadius) * s.bounding_radius);
    p.scale = std::clamp(roundTo(logUniform(rng, kRandomPatchScale), 100.0), kRandomPatchScale.lo,
                         kRandomPatchScale.hi);
    f.patches.push_back(p);
  }
  if (rng.bernoulli(kRandomAnisotropicShare)) {
    f.easy_axis_ratio = std::clamp(milli(logUniform(rng, kRandomEasyAxisRatio)), kRandomEasyAxisRatio.lo, 1.0);
    f.easy_axis_yaw = std::min(milli(uniform(rng, kRandomEasyAxisYaw)), kRandomEasyAxisYaw.hi);
  } else {
    f.easy_axis_ratio = 1.0;
    f.easy_axis_yaw = 0.0;
  }
  // A third of the bounding radius, at most the loader's default 4 cm: small
  // objects keep a dozen support points.
  f.support_spacing = std::min(0.04, milli(s.bounding_radius / 3.0));
  s.contact_friction = milli(uniform(rng, kRandomContactFriction));
  s.height = len(uniform(rng, kRandomHeight));
  for (std::uint8_t& c : s.colour_rgb) c = static_cast<std::uint8_t>(uniformInt(rng, 40, 230));
  return true;
}

RandomShape classOfIndex(Rng& rng) { return static_cast<RandomShape>(uniformInt(rng, 0, 3)); }

ObjectSpec drawOne(std::uint64_t seed, int index, const WorldParams& world, RandomObjectDraw& draw,
                   RandomShape& cls) {
  Rng rng(splitmix64(splitmix64(seed) + static_cast<std::uint64_t>(index)));
  cls = classOfIndex(rng);
  ObjectSpec s;
  RawShape raw;
  for (int attempt = 0;; ++attempt) {
    if (attempt == kMaxAttempts) throw std::runtime_error("random objects: no acceptable shape drawn");
    raw = drawRawShape(rng, cls);
    s = ObjectSpec{};
    std::ostringstream name;
    name << 's' << seed << '_' << index << '_' << kindOf(raw);
    s.name = name.str();
    s.parts = scaleShape(raw, uniform(rng, kRandomBoundingRadius));
    if (shapeAcceptable(s, cls)) break;
    ++draw.shape_redrawn;
  }
  for (int attempt = 0;; ++attempt) {
    if (attempt == kMaxAttempts) throw std::runtime_error("random objects: no movable properties drawn");
    if (!drawProperties(rng, s)) continue;  // centre of mass outside the footprint
    finalizeObjectSpec(s, "random object '" + s.name + "'");
    if (robotCanSlide(s, world)) break;
    ++draw.immovable_redrawn;
  }
  std::ostringstream description;
  description << "random object " << index << " of seed " << seed << " (" << kindOf(raw)
              << (isAnisotropic(s) ? ", anisotropic" : "") << ")";
  s.description = description.str();
  return s;
}

}  // namespace

RandomObjectDraw drawRandomObjects(int count, std::uint64_t seed, const WorldParams& world) {
  if (count < 1 || count > kMaxRandomObjects)
    throw InputError("random objects: the count must be in 1.." + std::to_string(kMaxRandomObjects) + " (got " +
                     std::to_string(count) + ")");
  RandomObjectDraw draw;
  for (int i = 0; i < count; ++i) {
    RandomShape cls{};
    draw.objects.push_back(drawOne(seed, i, world, draw, cls));
    draw.shapes.push_back(cls);
  }
  return draw;
}

std::optional<int> parseRandomObjectCount(const std::string& text, const std::string& option) {
  const std::string prefix = "random:";
  if (text.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string n = text.substr(prefix.size());
  const bool digits = !n.empty() && n.size() <= 6 && std::all_of(n.begin(), n.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  const long v = digits ? std::stol(n) : 0;
  if (v < 1 || v > kMaxRandomObjects)
    throw InputError(option + ": random:N needs N in 1.." + std::to_string(kMaxRandomObjects) + " (got '" + text +
                     "')");
  return static_cast<int>(v);
}

}  // namespace cp::sim
