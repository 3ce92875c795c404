#include "eval/exact_trials.hpp"

#include <cstdio>
#include <cstdlib>

#include "core/errors.hpp"

namespace cp::eval {

namespace {
const char* const kHeader = "delivered,corridor_violated,object_violated,time_s,robot_path_m,object_path_m";
}

ExactTrialsWriter::ExactTrialsWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!(out_ << kHeader << '\n' << std::flush)) throw InputError(file.string() + ": cannot write");
}

void ExactTrialsWriter::append(const TrialResult& r) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%d,%d,%d,%.17g,%.17g,%.17g\n", r.delivered ? 1 : 0, r.corridor_violated ? 1 : 0,
                r.object_violated ? 1 : 0, r.time_s, r.robot_path_m, r.object_path_m);
  out_ << buf << std::flush;
  if (!out_) throw RuntimeFault(file_.string() + ": cannot write a trial's row (disk full?)");
}

ExactTrialsReader::ExactTrialsReader(const std::filesystem::path& file) : file_(file), in_(file) {
  std::string header;
  if (!in_ || !std::getline(in_, header)) throw InputError(file.string() + ": missing or empty");
  if (header != kHeader) throw InputError(file.string() + ": not a trials_exact.csv (header '" + header + "')");
}

bool ExactTrialsReader::next(TrialResult& r) {
  std::string line;
  if (!std::getline(in_, line)) return false;
  ++rows_;
  int d = 0, c = 0, o = 0, used = 0;
  double t = 0, rp = 0, op = 0;
  if (std::sscanf(line.c_str(), "%d,%d,%d,%lf,%lf,%lf%n", &d, &c, &o, &t, &rp, &op, &used) != 6 ||
      static_cast<std::size_t>(used) != line.size())
    throw InputError(file_.string() + ": line " + std::to_string(rows_ + 1) + ": malformed row '" + line + "'");
  r.delivered = d != 0;
  r.corridor_violated = c != 0;
  r.object_violated = o != 0;
  r.time_s = t;
  r.robot_path_m = rp;
  r.object_path_m = op;
  return true;
}

}  // namespace cp::eval
