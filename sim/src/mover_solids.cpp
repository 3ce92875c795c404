#include "mover_solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace cp::sim::render {

namespace {
constexpr int kEllipseVertices = 20;  // the shoulders' outline, convex
constexpr int kShadeFacets = 16;      // shading steps around a round side
}  // namespace

std::vector<MoverSolid> placeMoverSolids(const std::vector<MoverState>& movers, const Colour& robot_colour,
                                         double max_height, const MoverLook& look) {
  std::vector<MoverSolid> out;
  out.reserve(movers.size());
  for (const MoverState& m : movers) {
    MoverSolid s;
    s.centre = m.position;
    s.radius = m.radius;
    if (m.kind == MoverKind::Robot) {
      s.person = false;
      s.top = Cylinder{m.position, m.radius, std::min(look.robot_height, max_height)};
      s.top_colour = robot_colour;
      s.body_colour = robot_colour;
      out.push_back(s);
      continue;
    }
    const double head = std::min(look.head_height, max_height);
    const double shoulders = std::min(look.shoulder_height, 0.85 * head);
    // Wide across the heading (the y axis of the mover's frame), shallow along it.
    const Pose2 frame{m.position.x(), m.position.y(), m.heading};
    s.shoulders.height = shoulders;
    for (int k = 0; k < kEllipseVertices; ++k) {
      const double a = 2.0 * kPi * k / kEllipseVertices;
      s.shoulders.vertices.push_back(
          frame.transformToWorld(Vec2(look.shoulder_depth_share * m.radius * std::cos(a), m.radius * std::sin(a))));
    }
    for (std::size_t i = 0; i < s.shoulders.vertices.size(); ++i)
      s.shoulders.normals.push_back(
          edgeNormal(s.shoulders.vertices[i], s.shoulders.vertices[(i + 1) % s.shoulders.vertices.size()]));
    s.top = Cylinder{m.position, look.head_radius_share * m.radius, head};
    s.body_colour = look.clothes;
    s.top_colour = look.hair;
    out.push_back(s);
  }
  return out;
}

RayHit intersectMovers(const std::vector<MoverSolid>& solids, const Vec3& o, const Vec3& d, Colour& colour,
                       int& part) {
  RayHit best;
  const Vec2 d2 = d.head<2>();
  const double dd = d2.squaredNorm();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const MoverSolid& s = solids[i];
    // Skip rays that pass the bounding cylinder: the part of the ray between
    // the floor and the solid's top must come within its radius (a steep
    // ray from above spans little of the floor; dd ~ 0: straight down).
    const Vec2 rel = s.centre - o.head<2>();
    if (dd > 1e-18) {
      const double top = std::max(s.top.height, s.shoulders.height);
      double lo = 0.0, hi = std::numeric_limits<double>::infinity();
      if (d.z() < 0.0) {
        lo = std::max(0.0, (top - o.z()) / d.z());
        hi = -o.z() / d.z();
      } else if (d.z() > 0.0) {
        hi = (top - o.z()) / d.z();
      } else if (o.z() < 0.0 || o.z() > top) {
        continue;
      }
      if (!(hi >= lo)) continue;
      const double t = std::clamp(rel.dot(d2) / dd, lo, hi);
      if ((rel - t * d2).squaredNorm() > s.radius * s.radius * 1.0001 + 1e-6) continue;
    }
    const RayHit top = intersect(s.top, o, d);
    if (top.s < best.s) {
      best = top;
      colour = s.top_colour;
      part = 2 * static_cast<int>(i) + 1;
    }
    if (!s.person) continue;
    const RayHit body = intersect(s.shoulders, o, d);
    if (body.s < best.s) {
      best = body;
      colour = s.body_colour;
      part = 2 * static_cast<int>(i);
    }
  }
  // A round side shaded by its exact normal differs from pixel to pixel, so
  // every pixel of it would be supersampled (8x the cost of a frame with four
  // people): shade it by 16 facets, uniform within each, like the shoulders.
  if (best.face == Face::Side) {
    const double a = std::atan2(best.normal.y(), best.normal.x());
    const double snapped = std::round(a / (2.0 * kPi / kShadeFacets)) * (2.0 * kPi / kShadeFacets);
    best.normal = Vec2(std::cos(snapped), std::sin(snapped));
  }
  return best;
}

}  // namespace cp::sim::render
