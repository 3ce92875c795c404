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

void writeTrialsCsv(const std::vector<TrialResult>& results, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write");
  out << "controller,path,width,object,trial,seed,delivered,corridor_violated,success,time_s,robot_path_m,"
         "object_path_m,final_error_m,max_violation_m,object_violated,success_object_only,robot_estimate_error_m,"
         "object_estimate_error_m,end_state,reason\n";
  // NaN (no estimate: perfect sensing never reports one) as an empty cell.
  const auto cell = [](double v) {
    char c[32] = "";
    if (!std::isnan(v)) std::snprintf(c, sizeof c, "%.4f", v);
    return std::string(c);
  };
  char buf[256];
  for (const auto& r : results) {
    std::snprintf(buf, sizeof buf, "%s,%s,%.2f,%s,%d,%llu,%d,%d,%d,%.3f,%.3f,%.3f,%.4f,%.4f,%d,%d\n", r.spec.controller.c_str(),
                  r.spec.path.c_str(), r.spec.width, r.spec.object.c_str(), r.spec.trial,
                  static_cast<unsigned long long>(r.spec.seed), r.delivered ? 1 : 0, r.corridor_violated ? 1 : 0,
                  r.success() ? 1 : 0, r.time_s, r.robot_path_m, r.object_path_m, r.final_error_m,
                  r.max_violation_m, r.object_violated ? 1 : 0, r.successObjectOnly() ? 1 : 0);
    std::string reason = r.reason;  // quoted: a reason may hold commas
    for (std::size_t i = 0; (i = reason.find('"', i)) != std::string::npos; i += 2) reason.insert(i, 1, '"');
    std::string line(buf);
    line.pop_back();  // the newline
    out << line << ',' << cell(r.robot_estimate_error_m) << ',' << cell(r.object_estimate_error_m) << ','
        << r.end_state << ",\"" << reason << "\"\n";
  }
}

double paperTableI(const std::string& path, double width) {
  const bool straight = path == "straight";
  if (std::abs(width - 1.8) < 1e-6) return straight ? 100 : 96;
  if (std::abs(width - 1.6) < 1e-6) return straight ? 92 : 84;
  if (std::abs(width - 1.4) < 1e-6) return straight ? 88 : 76;
  return -1;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
}

namespace {
std::string percent(int num, int den) {
  if (den == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * num / den);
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
  e.time_ratio = median(times);
  e.path_ratio = median(paths);
  return e;
}

std::string summaryMarkdown(const std::vector<TrialResult>& results, const SummaryOptions& opts) {
  std::vector<std::string> controllers, paths;
  std::set<double> widths_set;
  std::map<std::tuple<std::string, std::string, double>, CellRates> cells;
  std::map<std::tuple<std::string, std::string, double>, std::vector<const TrialResult*>> members;
  for (const auto& r : results) {
    if (std::find(controllers.begin(), controllers.end(), r.spec.controller) == controllers.end())
      controllers.push_back(r.spec.controller);
    if (std::find(paths.begin(), paths.end(), r.spec.path) == paths.end()) paths.push_back(r.spec.path);
    widths_set.insert(r.spec.width);
    members[{r.spec.controller, r.spec.path, r.spec.width}].push_back(&r);
    CellRates& c = cells[{r.spec.controller, r.spec.path, r.spec.width}];
    ++c.trials;
    c.success += r.success() ? 1 : 0;
    c.delivered += r.delivered ? 1 : 0;
    c.success_object_only += r.successObjectOnly() ? 1 : 0;
  }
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
        auto it = cells.find({ctrl, p, w});
        if (it == cells.end()) {
          md << " - |";
          continue;
        }
        const CellRates& c = it->second;
        const int num = rate == Rate::Delivered ? c.delivered : rate == Rate::ObjectOnly ? c.success_object_only : c.success;
        md << " " << percent(num, c.trials) << " (" << c.trials << ") |";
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
        auto it = members.find({ctrl, p, w});
        if (it == members.end()) {
          md << " - |";
          continue;
        }
        const CellEfficiency e = cellEfficiency(it->second, path_length[p], opts.v_max);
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
    int n = 0, s = 0, d = 0;
    for (const auto& [key, c] : cells)
      if (std::get<0>(key) == ctrl) n += c.trials, s += c.success, d += c.delivered;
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

void writeSummary(const std::vector<TrialResult>& results, const std::filesystem::path& file,
                  const SummaryOptions& opts) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write");
  out << summaryMarkdown(results, opts);
}

}  // namespace cp::eval
