#include "eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <sstream>

#include "core/errors.hpp"

namespace cp::eval {

namespace {

const char* const kTrialsCsvHeader =
    "controller,path,width,object,trial,seed,delivered,corridor_violated,success,time_s,robot_path_m,"
    "object_path_m,final_error_m,max_violation_m,object_violated,success_object_only,robot_estimate_error_m,"
    "object_estimate_error_m,movers,contacts,min_clearance_m,time_stopped_s,replans,end_state,reason\n";

std::string trialsCsvRow(const TrialResult& r) {
  // NaN (no estimate: perfect sensing never reports one) as an empty cell.
  const auto cell = [](double v) {
    char c[32] = "";
    if (!std::isnan(v)) std::snprintf(c, sizeof c, "%.4f", v);
    return std::string(c);
  };
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s,%s,%.2f,%s,%d,%llu,%d,%d,%d,%.3f,%.3f,%.3f,%.4f,%.4f,%d,%d", r.spec.controller.c_str(),
                r.spec.path.c_str(), r.spec.width, r.spec.object.c_str(), r.spec.trial,
                static_cast<unsigned long long>(r.spec.seed), r.delivered ? 1 : 0, r.corridor_violated ? 1 : 0,
                r.success() ? 1 : 0, r.time_s, r.robot_path_m, r.object_path_m, r.final_error_m, r.max_violation_m,
                r.object_violated ? 1 : 0, r.successObjectOnly() ? 1 : 0);
  std::string reason = r.reason;  // quoted: a reason may hold commas
  for (std::size_t i = 0; (i = reason.find('"', i)) != std::string::npos; i += 2) reason.insert(i, 1, '"');
  // The movers' columns (eval --movers): empty clearance without movers.
  char movers[128];
  std::snprintf(movers, sizeof movers, "%s,%d,%s,%.2f,%d", r.movers_kind.c_str(), r.contacts, cell(r.min_clearance_m).c_str(), r.time_stopped_s,
                r.replans);
  return std::string(buf) + ',' + cell(r.robot_estimate_error_m) + ',' + cell(r.object_estimate_error_m) + ',' +
         movers + ',' + r.end_state + ",\"" + reason + "\"\n";
}

}  // namespace

TrialsCsvWriter::TrialsCsvWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!out_) throw InputError(file.string() + ": cannot write");
  out_ << kTrialsCsvHeader << std::flush;
  if (!out_) throw InputError(file.string() + ": cannot write");
}

void TrialsCsvWriter::append(const TrialResult& r) {
  out_ << trialsCsvRow(r) << std::flush;
  if (!out_) throw RuntimeFault(file_.string() + ": cannot write a trial's row (disk full?)");
}

void writeTrialsCsv(const std::vector<TrialResult>& results, const std::filesystem::path& file) {
  TrialsCsvWriter csv(file);
  for (const auto& r : results) csv.append(r);
}

double paperTableI(const std::string& path, double width) {
  const bool straight = path == "straight";
  if (std::abs(width - 1.8) < 1e-6) return straight ? 100 : 96;
  if (std::abs(width - 1.6) < 1e-6) return straight ? 92 : 84;
  if (std::abs(width - 1.4) < 1e-6) return straight ? 88 : 76;
  return -1;
}

namespace {
std::string percent(std::uint64_t num, std::uint64_t den) {
  if (den == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * static_cast<double>(num) / static_cast<double>(den));
  return buf;
}
}  // namespace

CellEfficiency cellEfficiency(const std::vector<const TrialResult*>& cell, double path_length, double v_max) {
  std::vector<double> times, paths;
  for (const TrialResult* r : cell) {
    if (!r->delivered) continue;
    times.push_back(r->time_s / (path_length / v_max));
    if (r->object_path_m > 1e-9) paths.push_back(r->robot_path_m / r->object_path_m);
  }
  CellEfficiency e;
  e.delivered = static_cast<int>(times.size());
  e.time_ratio = medianOf(times);
  e.path_ratio = medianOf(paths);
  return e;
}

CellEfficiency cellEfficiency(const TallyCell& cell, double path_length, double v_max) {
  CellEfficiency e;
  e.delivered = static_cast<int>(cell.delivered_time_s.count());
  e.time_ratio = cell.delivered_time_s.median() / (path_length / v_max);
  e.path_ratio = cell.delivered_path_ratio.median();
  return e;
}

std::string summaryMarkdown(const EvalTally& tally, const SummaryOptions& opts) {
  const std::vector<std::string>& controllers = tally.controllers();
  const std::vector<std::string>& paths = tally.paths();
  std::set<double> widths_set;
  for (const TallyCell& c : tally.cells()) widths_set.insert(c.width);
  const std::vector<double> widths(widths_set.rbegin(), widths_set.rend());  // wide to narrow, as in Table I
  std::ostringstream md;
  auto header = [&] {
    md << "| path |";
    for (double w : widths) md << " w = " << w << " m |";
    md << "\n|---|";
    for (std::size_t i = 0; i < widths.size(); ++i) md << "---|";
    md << "\n";
  };
  enum class Rate { Success, Delivered, ObjectOnly };
  auto table = [&](const std::string& ctrl, Rate rate) {
    header();
    for (const auto& p : paths) {
      md << "| " << p << " |";
      for (double w : widths) {
        const TallyCell* c = tally.find(ctrl, p, w);
        if (!c) {
          md << " - |";
          continue;
        }
        const std::uint64_t num =
            rate == Rate::Delivered ? c->delivered : rate == Rate::ObjectOnly ? c->success_object_only : c->success;
        md << " " << percent(num, c->trials) << " (" << c->trials << ") |";
      }
      md << "\n";
    }
    md << "\n";
  };
  std::map<std::string, double> path_length;
  for (const auto& p : paths) path_length[p] = protocolPath(p).length();
  auto efficiency = [&](const std::string& ctrl) {
    header();
    for (const auto& p : paths) {
      md << "| " << p << " |";
      for (double w : widths) {
        const TallyCell* c = tally.find(ctrl, p, w);
        if (!c) {
          md << " - |";
          continue;
        }
        const CellEfficiency e = cellEfficiency(*c, path_length[p], opts.v_max);
        char buf[64];
        if (e.delivered == 0)
          std::snprintf(buf, sizeof buf, " - |");
        else
          std::snprintf(buf, sizeof buf, " %.2f / %.2f |", e.time_ratio, e.path_ratio);
        md << buf;
      }
      md << "\n";
    }
    md << "\n";
  };
  md << "# Evaluation summary (protocol: " << opts.protocol << ")\n\n";
  md << "Success = delivered within the goal tolerance and no corridor violation (paper, Table I). "
        "Each cell: rate (trials).\n\n";
  for (const auto& ctrl : controllers) {
    std::uint64_t n = 0, s = 0, d = 0;
    for (const TallyCell& c : tally.cells())
      if (c.controller == ctrl) n += c.trials, s += c.success, d += c.delivered;
    md << "## " << ctrl << "\n\n";
    md << "Overall: success " << percent(s, n) << ", delivered " << percent(d, n) << " of " << n << " trials.\n\n";
    md << "Success rate:\n\n";
    table(ctrl, Rate::Success);
    md << "Delivery rate (corridor violations allowed):\n\n";
    table(ctrl, Rate::Delivered);
    md << "Success judged on the object's disc alone (the robot may leave the corridor; beside the paper's "
          "criterion, not instead of it):\n\n";
    table(ctrl, Rate::ObjectOnly);
    md << "Efficiency of the delivered trials, median time / (path length / V_max) and median "
          "robot path / object path (1 / 1 = straight at V_max with the robot never leaving the object):\n\n";
    efficiency(ctrl);
  }
  bool sampled = false;
  for (const TallyCell& c : tally.cells())
    sampled = sampled || !c.delivered_time_s.exact() || !c.delivered_path_ratio.exact();
  if (sampled)
    md << "Where a cell delivered more than " << BoundedSample::kCapacity
       << " trials, its medians are those of a uniform sample of that many (trials.csv holds every trial).\n\n";
  md << opts.sections;
  md << "## Paper, Table I (real Robotino, success rate)\n\n";
  header();
  for (const auto& p : paths) {
    md << "| " << p << " |";
    for (double w : widths) {
      const double v = paperTableI(p, w);
      if (v < 0) {
        md << (std::abs(w - 1.0) < 1e-6 ? " 68% delivered |" : " - |");
      } else {
        md << " " << v << "% |";
      }
    }
    md << "\n";
  }
  return md.str();
}

std::string summaryMarkdown(const std::vector<TrialResult>& results, const SummaryOptions& opts) {
  return summaryMarkdown(tallyOf(results), opts);
}

void writeSummary(const EvalTally& tally, const std::filesystem::path& file, const SummaryOptions& opts) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write");
  out << summaryMarkdown(tally, opts);
  if (!out.flush()) throw RuntimeFault(file.string() + ": cannot write (disk full?)");
}

}  // namespace cp::eval
