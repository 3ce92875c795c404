#include "sim/support_points.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace cp::sim {

namespace {

void footprintBounds(const ObjectSpec& spec, Vec2& lo, Vec2& hi) {
  lo = Vec2::Constant(1e9);
  hi = Vec2::Constant(-1e9);
  for (const ObjectPart& part : spec.parts) {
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
}

std::vector<Vec2> gridInside(const ObjectSpec& spec, const Vec2& lo, const Vec2& hi, double spacing) {
  std::vector<Vec2> pts;
  const int nx = std::max(1, static_cast<int>(std::round((hi.x() - lo.x()) / spacing)));
  const int ny = std::max(1, static_cast<int>(std::round((hi.y() - lo.y()) / spacing)));
  const double sx = (hi.x() - lo.x()) / nx, sy = (hi.y() - lo.y()) / ny;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Vec2 p = lo + Vec2((i + 0.5) * sx, (j + 0.5) * sy);
      if (spec.contains(p)) pts.push_back(p);
    }
  return pts;
}

}  // namespace

SupportDistribution computeSupportPoints(const ObjectSpec& spec, int max_points) {
  Vec2 lo, hi;
  footprintBounds(spec, lo, hi);
  double spacing = spec.friction.support_spacing;
  std::vector<Vec2> pts = gridInside(spec, lo, hi, spacing);
  for (int guard = 0; static_cast<int>(pts.size()) > max_points && guard < 100; ++guard) {
    spacing *= 1.1;
    pts = gridInside(spec, lo, hi, spacing);
  }
  for (int guard = 0; pts.size() < 3 && guard < 100; ++guard) {
    spacing *= 0.8;
    pts = gridInside(spec, lo, hi, spacing);
  }

  // Linear pressure q_i = a + b . (p_i - centroid) with sum q_i = 1 and
  // sum q_i p_i = com; points whose fitted pressure is negative are dropped and
  // the fit is repeated on the rest.
  std::vector<char> active(pts.size(), 1);
  std::vector<double> q(pts.size(), 0.0);
  for (int round = 0; round < 20; ++round) {
    int n = 0;
    Vec2 centroid = Vec2::Zero();
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (active[i]) {
        centroid += pts[i];
        ++n;
      }
    centroid /= n;
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (active[i]) S += (pts[i] - centroid) * (pts[i] - centroid).transpose();
    Vec2 b = Vec2::Zero();
    const Vec2 shift = spec.com_offset - centroid;
    if (std::abs(S.determinant()) > 1e-18)
      b = S.ldlt().solve(shift);
    else if (S.trace() > 1e-18)  // collinear points: fit along their line only
      b = shift * (1.0 / S.trace());
    bool negative = false;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      q[i] = active[i] ? 1.0 / n + b.dot(pts[i] - centroid) : 0.0;
      if (active[i] && q[i] < 0.0) negative = true;
    }
    if (!negative) break;
    int remaining = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (active[i] && q[i] <= 0.0) active[i] = 0;
      remaining += active[i];
    }
    if (remaining < 3) break;
  }
  double total = 0.0;
  for (double& v : q) {
    v = std::max(v, 0.0);
    total += v;
  }
  SupportDistribution out;
  double polar = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (q[i] <= 0.0) continue;
    const double share = q[i] / total;
    out.points.emplace_back(pts[i], share);
    polar += share * (pts[i] - spec.com_offset).squaredNorm();
  }
  // Each point stands for a cell of spacing^2: add the cell's own polar moment.
  out.inertia_per_kg_about_com = polar + spacing * spacing / 6.0;
  return out;
}

}  // namespace cp::sim
