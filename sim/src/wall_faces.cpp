#include "wall_faces.hpp"

#include <algorithm>
#include <cmath>

namespace cp::sim {

namespace {

// A pseudo-angle of (x, y) != 0 in [0, 4): monotone in atan2 (counter-
// clockwise from +x), without the libm call each ray would pay.
double pseudoAngle(double x, double y) {
  if (y >= 0.0) return x >= 0.0 ? y / (x + y) : 1.0 - x / (y - x);
  return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

}  // namespace

void WallFaces::build(const OccupancyGrid& map, bool border_walls) {
  faces_.clear();
  // What lies in cell (x, y): 0 open, 1 blocked, 2 nothing (beyond the map
  // without border walls: a ray that leaves the map meets no wall).
  auto state = [&](int x, int y) {
    if (!map.inBounds(x, y)) return border_walls ? 1 : 2;
    return map.at(x, y) == 0 ? 0 : 1;
  };
  // The faces on one grid line, runs merged: `before(k)` / `after(k)` are
  // the cells on either side at position k along the line.
  auto line = [&](int axis, int at, int length, auto before, auto after) {
    int run_step = 0, run_from = 0;
    for (int k = 0; k <= length; ++k) {
      int step = 0;
      if (k < length) {
        const int a = before(k), b = after(k);
        if (a == 0 && b == 1) step = 1;        // open -> blocked stepping +
        else if (a == 1 && b == 0) step = -1;  // blocked <- open stepping -
      }
      if (step != run_step) {
        if (run_step != 0) faces_.push_back({axis, run_step, double(at), double(run_from), double(k)});
        run_step = step;
        run_from = k;
      }
    }
  };
  for (int x = 0; x <= map.width; ++x)
    line(0, x, map.height, [&](int y) { return state(x - 1, y); }, [&](int y) { return state(x, y); });
  for (int y = 0; y <= map.height; ++y)
    line(1, y, map.width, [&](int x) { return state(x, y - 1); }, [&](int x) { return state(x, y); });
}

void WallFaces::look(const Vec2& eye) {
  eye_ = eye;
  std::vector<Entry> front;
  front.reserve(faces_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const WallFace& f = faces_[i];
    const double e_at = f.axis == 0 ? eye.x() : eye.y(), e_along = f.axis == 0 ? eye.y() : eye.x();
    // Only a face the eye is in front of can be the first one a ray crosses
    // (from open floor into a blocked cell).
    if (!(f.step > 0 ? e_at < f.at : e_at > f.at)) continue;
    const double da = f.at - e_at, dl = std::clamp(e_along, f.lo, f.hi) - e_along;
    front.push_back({da * da + dl * dl, static_cast<int>(i)});
  }
  std::sort(front.begin(), front.end(), [](const Entry& a, const Entry& b) { return a.dmin2 < b.dmin2; });
  // The bins [first, last] of each face's directions (wrapping past 4).
  std::vector<std::pair<int, int>> range(front.size());
  auto bin = [](double p) { return std::clamp(static_cast<int>(p * (kBins / 4.0)), 0, kBins - 1); };
  for (std::size_t k = 0; k < front.size(); ++k) {
    const WallFace& f = faces_[front[k].face];
    auto rel = [&](double along) {
      return f.axis == 0 ? Vec2(f.at - eye.x(), along - eye.y()) : Vec2(along - eye.x(), f.at - eye.y());
    };
    const Vec2 a = rel(f.lo), b = rel(f.hi);
    double pa = pseudoAngle(a.x(), a.y()), pb = pseudoAngle(b.x(), b.y());
    if (pa > pb) std::swap(pa, pb);
    // A face in front of the eye spans less than half a turn: more means
    // it straddles the +x direction (pseudo-angle 0 = 4). A little margin
    // so that a ray through an end point rounds into the face's bins.
    constexpr double kMargin = 1e-9;
    if (pb - pa > 2.0)
      range[k] = {bin(pb - kMargin), bin(pa + kMargin) + kBins};
    else
      range[k] = {bin(pa - kMargin), bin(pb + kMargin)};
  }
  bin_start_.assign(kBins + 1, 0);
  for (const auto& [lo, hi] : range)
    for (int b = lo; b <= hi; ++b) ++bin_start_[b % kBins + 1];
  for (int b = 0; b < kBins; ++b) bin_start_[b + 1] += bin_start_[b];
  bin_faces_.resize(bin_start_[kBins]);
  std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (std::size_t k = 0; k < front.size(); ++k)  // nearest first in every bin
    for (int b = range[k].first; b <= range[k].second; ++b) bin_faces_[fill[b % kBins]++] = front[k];
}

bool WallFaces::first(const Vec2& dir, double s_max, double& s, const WallFace*& face) const {
  const int b = std::clamp(static_cast<int>(pseudoAngle(dir.x(), dir.y()) * (kBins / 4.0)), 0, kBins - 1);
  const double len2 = dir.squaredNorm();
  double best = s_max;
  face = nullptr;
  for (int k = bin_start_[b]; k < bin_start_[b + 1]; ++k) {
    const Entry& e = bin_faces_[k];
    if (!(e.dmin2 < best * best * len2)) break;  // this face and all after it are farther
    const WallFace& f = faces_[e.face];
    const double d_at = f.axis == 0 ? dir.x() : dir.y(), d_along = f.axis == 0 ? dir.y() : dir.x();
    if (d_at == 0.0) continue;
    const double t = (f.at - (f.axis == 0 ? eye_.x() : eye_.y())) / d_at;
    if (!(t > 0.0 && t < best)) continue;
    const double along = (f.axis == 0 ? eye_.y() : eye_.x()) + t * d_along;
    if (along < f.lo || along > f.hi) continue;
    best = t;
    face = &f;
  }
  if (face == nullptr) return false;
  s = best;
  return true;
}

}  // namespace cp::sim
