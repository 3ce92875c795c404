#pragma once
// The classes eval reports objects by (a table per class in summary.md):
// the footprint's kind, read from the parts alone so that an object written
// to a file and read back, or written by hand, lands in the same class.
#include <string>

#include "sim/object_set.hpp"

namespace cp::sim {

enum class ShapeClass {
  Circle,   ///< one circle part
  Box,      ///< one polygon part that is a rectangle
  Polygon,  ///< one convex polygon part that is not a rectangle
  Union,    ///< two or more parts (an L, a T, a U: concave footprints)
};

/// The footprint's class. A four-vertex part counts as a rectangle when each
/// corner's edges are perpendicular to within 1e-6 of their lengths' product
/// (vertices written with a few digits keep a rectangle's corners that square).
ShapeClass shapeClassOf(const ObjectSpec& spec);

/// "circle" | "box" | "polygon" | "union".
std::string shapeClassName(ShapeClass c);

/// The friction is anisotropic (easy_axis_ratio < 1): the fifth class of
/// eval's tables, across the shape classes.
bool isAnisotropic(const ObjectSpec& spec);

/// easy_axis_ratio at or below which an object rolls along its axis like a
/// caster cart (a "rail"): friction across the axis at least 3.3 times that
/// along it. The sixth class of eval's tables, inside the anisotropic one.
constexpr double kRailMaxEasyAxisRatio = 0.3;

/// easy_axis_ratio <= kRailMaxEasyAxisRatio.
bool isRail(const ObjectSpec& spec);

}  // namespace cp::sim
