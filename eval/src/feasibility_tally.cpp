#include "eval/feasibility_tally.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <sstream>

#include "eval/oracle_controller.hpp"

namespace cp::eval {

namespace {

constexpr std::uint64_t kRan = 1, kDelivered = 2, kSuccess = 4;

std::uint64_t codeOf(std::uint64_t bits, int controller) { return (bits >> (4 * controller)) & 0xF; }

/// Whether any controller delivered the trial: its delivery bits, one per 4.
bool deliveredByAny(std::uint64_t bits) { return (bits & 0x2222222222222222ULL) != 0; }

std::string percent(std::uint64_t n, std::uint64_t of) {
  if (of == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * static_cast<double>(n) / static_cast<double>(of));
  return buf;
}

std::string widthText(double w) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", w);
  std::string s = buf;
  while (s.size() > 3 && s.back() == '0') s.pop_back();
  return s;
}

}  // namespace

int FeasibilityTally::indexOf(std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  names.push_back(name);
  return static_cast<int>(names.size()) - 1;
}

int FeasibilityTally::widthIndex(double w) {
  const auto it = std::find(widths_.begin(), widths_.end(), w);
  if (it != widths_.end()) return static_cast<int>(it - widths_.begin());
  widths_.push_back(w);
  return static_cast<int>(widths_.size()) - 1;
}

void FeasibilityTally::add(const TrialResult& r) {
  const auto known = std::find(controllers_.begin(), controllers_.end(), r.spec.controller);
  if (known == controllers_.end() && controllers_.size() >= kMaxControllers) return;
  const int c = indexOf(controllers_, r.spec.controller);
  if (r.spec.controller == kOracleName) oracle_index_ = c;
  const int p = indexOf(paths_, r.spec.path);
  const int w = widthIndex(r.spec.width);
  const int o = indexOf(objects_, r.spec.object);
  const std::array<int, 3> cell{c, p, w};
  if (std::find(cell_order_.begin(), cell_order_.end(), cell) == cell_order_.end()) cell_order_.push_back(cell);
  // 8 bits of path, 8 of width, 16 of object, 32 of trial index.
  const std::uint64_t key = (static_cast<std::uint64_t>(p & 0xFF) << 56) | (static_cast<std::uint64_t>(w & 0xFF) << 48) |
                            (static_cast<std::uint64_t>(o & 0xFFFF) << 32) |
                            static_cast<std::uint32_t>(r.spec.trial);
  const std::uint64_t code = kRan | (r.delivered ? kDelivered : 0) | (r.success() ? kSuccess : 0);
  std::uint64_t& bits = outcomes_[key];
  bits = (bits & ~(std::uint64_t{0xF} << (4 * c))) | (code << (4 * c));
}

std::vector<FeasibilityTally::Cell> FeasibilityTally::cells() const {
  std::map<std::array<int, 3>, Cell> by_cell;
  for (const auto& [key, bits] : outcomes_) {
    const int p = static_cast<int>(key >> 56), w = static_cast<int>((key >> 48) & 0xFF);
    const bool feasible = oracle_index_ >= 0 && deliveredByAny(bits);
    for (int c = 0; c < static_cast<int>(controllers_.size()); ++c) {
      const std::uint64_t code = codeOf(bits, c);
      if (!(code & kRan)) continue;
      Cell& cell = by_cell[{c, p, w}];
      ++cell.trials;
      cell.delivered += (code & kDelivered) ? 1 : 0;
      cell.success += (code & kSuccess) ? 1 : 0;
      if (feasible) {
        ++cell.feasible;
        cell.feasible_delivered += (code & kDelivered) ? 1 : 0;
        cell.feasible_success += (code & kSuccess) ? 1 : 0;
      }
    }
  }
  std::vector<Cell> out;
  for (const auto& idx : cell_order_) {
    Cell cell = by_cell[idx];
    cell.controller = controllers_[idx[0]];
    cell.path = paths_[idx[1]];
    cell.width = widths_[idx[2]];
    out.push_back(cell);
  }
  return out;
}

FeasibilityTally::Infeasible FeasibilityTally::infeasible(const std::string& path, double width) const {
  Infeasible n;
  if (oracle_index_ < 0) return n;
  const auto pi = std::find(paths_.begin(), paths_.end(), path);
  const auto wi = std::find(widths_.begin(), widths_.end(), width);
  if (pi == paths_.end() || wi == widths_.end()) return n;
  const int p = static_cast<int>(pi - paths_.begin()), w = static_cast<int>(wi - widths_.begin());
  for (const auto& [key, bits] : outcomes_) {
    if (static_cast<int>(key >> 56) != p || static_cast<int>((key >> 48) & 0xFF) != w) continue;
    const std::uint64_t code = codeOf(bits, oracle_index_);
    if (!(code & kRan)) continue;
    ++n.oracle_trials;
    n.oracle_failed += (code & kDelivered) ? 0 : 1;
    n.infeasible += deliveredByAny(bits) ? 0 : 1;
  }
  return n;
}

std::uint64_t FeasibilityTally::infeasibleTotal() const {
  std::uint64_t n = 0;
  for (const auto& path : paths_)
    for (double w : widths_) n += infeasible(path, w).infeasible;
  return n;
}

std::string FeasibilityTally::markdown() const {
  if (!hasOracle()) return {};
  std::ostringstream md;
  md << "## Feasibility (the oracle as reference)\n\n"
     << "A trial is feasible when the oracle (it reads the simulator's true object model and state) or any other "
        "controller of the sweep delivered the same trial: same path, width, object and trial index, so the same "
        "seed and start (a delivery proves it can be done). Infeasible: the oracle's trials nobody delivered; "
        "beside them, how many the oracle itself did not deliver.\n\n";
  md << "| path |";
  for (double w : widths_) md << " w = " << widthText(w) << " m |";
  md << "\n|---|";
  for (std::size_t i = 0; i < widths_.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& path : paths_) {
    md << "| " << path << " |";
    for (double w : widths_) {
      const Infeasible n = infeasible(path, w);
      md << " " << n.infeasible << " of " << n.oracle_trials << " infeasible (oracle failed " << n.oracle_failed
         << ") |";
    }
    md << "\n";
  }
  md << "\nTotal infeasible: " << infeasibleTotal() << ".\n\n";
  md << "| controller | path | w (m) | success (all) | success (feasible) | delivered (all) | delivered (feasible) "
        "| trials | feasible |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Cell& c : cells())
    md << "| " << c.controller << " | " << c.path << " | " << widthText(c.width) << " | "
       << percent(c.success, c.trials) << " | " << percent(c.feasible_success, c.feasible) << " | "
       << percent(c.delivered, c.trials) << " | " << percent(c.feasible_delivered, c.feasible) << " | " << c.trials
       << " | " << c.feasible << " |\n";
  md << "\n";
  return md.str();
}

}  // namespace cp::eval
