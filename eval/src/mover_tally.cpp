#include "eval/mover_tally.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cp::eval {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const std::size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  if (v.size() % 2) return v[k];
  const double upper = v[k];
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k) - 1, v.end());
  return 0.5 * (upper + v[k - 1]);
}

}  // namespace

void MoverTally::add(const TrialResult& r) {
  if (r.movers_kind.empty()) return;
  Row& row = rows_[r.spec.controller];
  ++row.trials;
  if (r.delivered) ++row.delivered;
  row.contacts += r.contacts;
  if (r.contacts > 0) ++row.trials_with_contact;
  row.replans += r.replans;
  if (std::isfinite(r.min_clearance_m)) row.min_clearance = std::min(row.min_clearance, r.min_clearance_m);
  row.stopped.push_back(r.time_stopped_s);
  ++kinds_[r.movers_kind];
}

std::string MoverTally::markdown() const {
  if (rows_.empty()) return "";
  std::string out =
      "## Movers\n\n"
      "People walking through each trial (`--movers`). A contact is a person within 1 cm of the robot or the "
      "object while that one moves towards them; time stopped is what the collision monitor held the push "
      "still (the time lost to movers); clearance is the smallest true gap to a person.\n\n"
      "| controller | trials | contacts | trials with contact | delivered | median time stopped (s) | "
      "max time stopped (s) | min clearance (m) | replans |\n|---|---|---|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& [name, row] : rows_) {
    const double worst = row.stopped.empty() ? 0.0 : *std::max_element(row.stopped.begin(), row.stopped.end());
    std::snprintf(buf, sizeof buf, "| %s | %ld | %ld | %ld | %.1f%% | %.1f | %.1f | %.3f | %ld |\n", name.c_str(),
                  row.trials, row.contacts, row.trials_with_contact, 100.0 * row.delivered / row.trials,
                  median(row.stopped), worst, row.min_clearance < 1e8 ? row.min_clearance : kNaN, row.replans);
    out += buf;
  }
  out += "\nKinds drawn:";
  for (const auto& [kind, n] : kinds_) {
    std::snprintf(buf, sizeof buf, " %s %ld;", kind.c_str(), n);
    out += buf;
  }
  out.back() = '.';
  out += "\n\n";
  return out;
}

}  // namespace cp::eval
