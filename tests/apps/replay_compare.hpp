#pragma once
// The estimates of a push, tick by tick, from its telemetry.csv, and how
// those of a replay compare with the live ones: the recording tests' harness.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace cp::test {

struct TickEstimate {
  bool robot = false, object = false;  ///< known on this tick
  double rx = 0, ry = 0, ryaw = 0, ox = 0, oy = 0;
  std::string state;
};

/// t (ms) -> the tick's estimates; the stop row (the last tick's time again) is left out.
inline std::map<long long, TickEstimate> telemetryTicks(const std::string& telemetry) {
  std::map<long long, TickEstimate> out;
  std::istringstream in(readFile(telemetry));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::vector<std::string> c = csvCells(line);
    if (c.size() < 19) continue;
    TickEstimate e;
    e.robot = !c[1].empty();
    e.object = !c[4].empty();
    if (e.robot) e.rx = std::stod(c[1]), e.ry = std::stod(c[2]), e.ryaw = std::stod(c[3]);
    if (e.object) e.ox = std::stod(c[4]), e.oy = std::stod(c[5]);
    e.state = c[18];
    out.emplace(std::llround(std::stod(c[0]) * 1000), e);  // emplace: the first row of a time
  }
  return out;
}

struct EstimateComparison {
  int matched = 0;            ///< ticks of both with robot and object known in both
  int missing = 0;            ///< live ticks the replay has not
  int known_differs = 0;      ///< ticks where one knows an estimate the other does not
  std::vector<double> diffs;  ///< m, robot and object position differences, sorted
  std::vector<double> object_diffs;  ///< m, the object's alone, sorted
  double worst_yaw = 0.0;     ///< rad
  double quantile(double q) const { return diffs.empty() ? 0.0 : diffs[static_cast<std::size_t>(q * (diffs.size() - 1))]; }
  double worst() const { return diffs.empty() ? 0.0 : diffs.back(); }
  double objectQuantile(double q) const {
    return object_diffs.empty() ? 0.0 : object_diffs[static_cast<std::size_t>(q * (object_diffs.size() - 1))];
  }
};

inline EstimateComparison compareEstimates(const std::map<long long, TickEstimate>& live,
                                           const std::map<long long, TickEstimate>& replay) {
  EstimateComparison r;
  for (const auto& [t, a] : live) {
    const auto it = replay.find(t);
    if (it == replay.end()) {
      ++r.missing;
      continue;
    }
    const TickEstimate& b = it->second;
    if (a.robot != b.robot || a.object != b.object) ++r.known_differs;
    if (!(a.robot && a.object && b.robot && b.object)) continue;
    ++r.matched;
    r.diffs.push_back(std::hypot(a.rx - b.rx, a.ry - b.ry));
    r.diffs.push_back(std::hypot(a.ox - b.ox, a.oy - b.oy));
    r.object_diffs.push_back(r.diffs.back());
    r.worst_yaw = std::max(r.worst_yaw, std::abs(std::remainder(a.ryaw - b.ryaw, 2 * M_PI)));
  }
  std::sort(r.diffs.begin(), r.diffs.end());
  std::sort(r.object_diffs.begin(), r.object_diffs.end());
  return r;
}

}  // namespace cp::test
