#pragma once
// The pushable objects of the simulator (data/objects.yaml), modelled on the
// paper's Fig. 7: their shape, mass, centre of mass and floor-friction model.
// Everything is in the object's body frame (x forward, y left, metres), whose
// origin is where World::objectPose() and the object's tag are.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace cp::sim {

/// One convex piece of an object's footprint. The footprint is the union of
/// its parts, so a concave object (an L) is several convex parts.
struct ObjectPart {
  enum class Kind { Circle, Polygon };
  Kind kind = Kind::Polygon;
  Vec2 centre = Vec2::Zero();   ///< Circle: centre in the body frame
  double radius = 0.0;          ///< Circle: radius, metres
  std::vector<Vec2> vertices;   ///< Polygon: convex, counter-clockwise, 3..8 vertices, body frame
};

/// A region of the footprint whose floor friction is scaled (a sticky corner,
/// a felt pad). Support points inside the disc get `scale` x the base friction.
struct FrictionPatch {
  Vec2 centre = Vec2::Zero();  ///< body frame
  double radius = 0.0;         ///< metres
  double scale = 1.0;          ///< multiplier of the base coefficient (> 0)
};

/// Floor friction: Coulomb friction distributed over support points of the
/// footprint, each carrying the share of the weight that puts the centre of
/// pressure at the centre of mass (as statics on a flat floor demands).
struct FrictionModel {
  /// Coulomb coefficient object-floor (dimensionless), before
  /// WorldParams::floor_friction_scale.
  double coefficient = 0.4;
  /// Anisotropy: friction along the easy (rolling) axis is `easy_axis_ratio`
  /// times `coefficient`; across it the full coefficient applies. 1 = isotropic.
  /// A wheeled toy has a ratio of ~0.1: it rolls along its wheels' direction.
  double easy_axis_ratio = 1.0;
  /// Direction of the easy axis in the body frame, radians (0 = body +x).
  double easy_axis_yaw = 0.0;
  /// Regions with scaled friction (a sticky corner makes the object turn).
  std::vector<FrictionPatch> patches;
  /// Support-point grid spacing, metres: finer resolves the pressure better,
  /// coarser is faster (each point is one friction constraint per substep).
  double support_spacing = 0.04;
};

struct ObjectSpec {
  std::string name;
  std::string description;         ///< one line, for reports
  std::vector<ObjectPart> parts;   ///< footprint = union of parts, body frame
  double mass = 1.0;               ///< kg, > 0
  Vec2 com_offset = Vec2::Zero();  ///< centre of mass in the body frame (inside the footprint)
  FrictionModel friction;
  /// Robot-object contact (bumper on surface) Coulomb coefficient.
  double contact_friction = 0.3;
  double height = 0.2;             ///< top face height above the floor, metres (tag and rendering)
  /// Smallest circle around the footprint (computed when loading), body frame.
  Vec2 bounding_centre = Vec2::Zero();
  double bounding_radius = 0.0;
  std::array<std::uint8_t, 3> colour_rgb{200, 60, 40};  ///< for rendering (RGB)

  /// True when body-frame point p lies inside the footprint.
  bool contains(const Vec2& p) const;
  /// Footprint area, m^2 (union of parts, by sampling when parts overlap).
  double area() const;
};

/// Reads the object set. Every error (missing file, YAML syntax, a missing or
/// bad key, a non-convex polygon, a centre of mass outside the footprint, a
/// duplicate name) throws cp::InputError naming the file and the full key.
///
/// Format: `objects: [ {name, description?, mass, height, colour?: [r,g,b],
/// com_offset?: [x,y], contact_friction?, shape: [part...], friction?: {...}} ]`
/// where a part is `{circle: {radius, centre?}}`, `{box: {size: [lx,ly],
/// centre?, yaw?}}` or `{polygon: [[x,y], ...]}`, and friction is
/// `{coefficient, easy_axis_ratio?, easy_axis_yaw?, support_spacing?,
/// patches?: [{centre, radius, scale}]}`.
std::vector<ObjectSpec> loadObjectSet(const std::filesystem::path& yaml);

/// Validates one spec and fills in bounding_centre / bounding_radius; throws
/// cp::InputError prefixed with `where` (used by the loader and by code that
/// builds objects by hand).
void finalizeObjectSpec(ObjectSpec& spec, const std::string& where);

/// The object called `name`; throws cp::InputError listing the valid names.
const ObjectSpec& findObject(const std::vector<ObjectSpec>& objects, const std::string& name);

/// The default object file shipped with the project (data/objects.yaml under
/// `source_dir`).
std::filesystem::path defaultObjectSetPath(const std::filesystem::path& source_dir);

/// Helpers to build specs in code (tests, benchmarks).
ObjectPart makeBoxPart(double length_x, double width_y, const Vec2& centre = Vec2::Zero(), double yaw = 0.0);
ObjectPart makeCirclePart(double radius, const Vec2& centre = Vec2::Zero());

}  // namespace cp::sim
