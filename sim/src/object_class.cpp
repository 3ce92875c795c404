#include "sim/object_class.hpp"

#include <cmath>

namespace cp::sim {

namespace {

bool isRectangle(const ObjectPart& p) {
  if (p.kind != ObjectPart::Kind::Polygon || p.vertices.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 a = p.vertices[(i + 1) % 4] - p.vertices[i];
    const Vec2 b = p.vertices[(i + 2) % 4] - p.vertices[(i + 1) % 4];
    if (std::abs(a.dot(b)) > 1e-6 * a.norm() * b.norm()) return false;
  }
  return true;
}

}  // namespace

ShapeClass shapeClassOf(const ObjectSpec& spec) {
  if (spec.parts.size() != 1) return ShapeClass::Union;
  const ObjectPart& p = spec.parts.front();
  if (p.kind == ObjectPart::Kind::Circle) return ShapeClass::Circle;
  return isRectangle(p) ? ShapeClass::Box : ShapeClass::Polygon;
}

std::string shapeClassName(ShapeClass c) {
  switch (c) {
    case ShapeClass::Circle: return "circle";
    case ShapeClass::Box: return "box";
    case ShapeClass::Polygon: return "polygon";
    case ShapeClass::Union: return "union";
  }
  return "union";
}

bool isAnisotropic(const ObjectSpec& spec) { return spec.friction.easy_axis_ratio < 1.0; }

bool isRail(const ObjectSpec& spec) { return spec.friction.easy_axis_ratio <= kRailMaxEasyAxisRatio; }

}  // namespace cp::sim
