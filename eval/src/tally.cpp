#include "eval/tally.hpp"

#include <algorithm>
#include <cmath>

namespace cp::eval {

double medianOf(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
}

void BoundedSample::add(double v) {
  ++seen_;
  if (values_.size() < kCapacity) {
    values_.push_back(v);
    return;
  }
  // Algorithm R: the seen_-th value replaces a kept one with probability
  // kCapacity / seen_, which keeps every value seen equally likely to be kept.
  rng_ ^= rng_ << 13;
  rng_ ^= rng_ >> 7;
  rng_ ^= rng_ << 17;
  const std::uint64_t j = rng_ % seen_;
  if (j < kCapacity) values_[static_cast<std::size_t>(j)] = v;
}

double BoundedSample::median() const { return medianOf(values_); }

const TallyCell* EvalTally::find(const std::string& controller, const std::string& path, double width) const {
  for (const TallyCell& c : cells_)
    if (c.controller == controller && c.path == path && c.width == width) return &c;
  return nullptr;
}

void EvalTally::add(const TrialResult& r) {
  const TrialSpec& s = r.spec;
  if (std::find(controllers_.begin(), controllers_.end(), s.controller) == controllers_.end())
    controllers_.push_back(s.controller);
  if (std::find(paths_.begin(), paths_.end(), s.path) == paths_.end()) paths_.push_back(s.path);
  auto* cell = const_cast<TallyCell*>(find(s.controller, s.path, s.width));
  if (!cell) {
    cells_.emplace_back();
    cell = &cells_.back();
    cell->controller = s.controller;
    cell->path = s.path;
    cell->width = s.width;
  }
  ++cell->trials;
  cell->success += r.success() ? 1 : 0;
  cell->delivered += r.delivered ? 1 : 0;
  cell->success_object_only += r.successObjectOnly() ? 1 : 0;
  if (r.delivered) {
    cell->delivered_time_s.add(r.time_s);
    // A delivered trial whose object never moved has no path ratio.
    if (r.object_path_m > 1e-9) cell->delivered_path_ratio.add(r.robot_path_m / r.object_path_m);
  }
  ++trials_;
  sim_time_s_ += r.time_s;
}

EvalTally tallyOf(const std::vector<TrialResult>& results) {
  EvalTally t;
  for (const TrialResult& r : results) t.add(r);
  return t;
}

}  // namespace cp::eval
