#include "eval/exact_trials.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace cp::eval {

namespace {
// The movers' columns come last: a sweep without --movers writes an empty
// kind and no clearance (NaN, an empty cell).
const char* const kHeader =
    "delivered,corridor_violated,object_violated,time_s,robot_path_m,object_path_m,movers,contacts,"
    "min_clearance_m,time_stopped_s,replans";

/// A mover kind is a word of eval/mover_scenarios (no comma, no space): anything else cannot round-trip.
bool plainWord(const std::string& s) { return s.find_first_of(", \t\r\n\"") == std::string::npos; }
}  // namespace

ExactTrialsWriter::ExactTrialsWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!(out_ << kHeader << '\n' << std::flush)) throw InputError(file.string() + ": cannot write");
}

void ExactTrialsWriter::append(const TrialResult& r) {
  if (!plainWord(r.movers_kind)) throw RuntimeFault(file_.string() + ": mover kind '" + r.movers_kind + "' is not a word");
  char clearance[32] = "";
  if (std::isfinite(r.min_clearance_m)) std::snprintf(clearance, sizeof clearance, "%.17g", r.min_clearance_m);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d,%d,%d,%.17g,%.17g,%.17g,%s,%d,%s,%.17g,%d\n", r.delivered ? 1 : 0,
                r.corridor_violated ? 1 : 0, r.object_violated ? 1 : 0, r.time_s, r.robot_path_m, r.object_path_m,
                r.movers_kind.c_str(), r.contacts, clearance, r.time_stopped_s, r.replans);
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
  const auto malformed = [&] {
    return InputError(file_.string() + ": line " + std::to_string(rows_ + 1) + ": malformed row '" + line + "'");
  };
  std::vector<std::string> cells;
  for (std::size_t from = 0;;) {
    const std::size_t comma = line.find(',', from);
    cells.push_back(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (cells.size() != 11) throw malformed();
  // Each cell whole, nothing left over: %.17g reads back as the same double.
  const auto number = [&](std::size_t i) {
    char* end = nullptr;
    const double v = std::strtod(cells[i].c_str(), &end);
    if (cells[i].empty() || *end != '\0') throw malformed();
    return v;
  };
  const auto integer = [&](std::size_t i) {
    const double v = number(i);
    if (v != std::floor(v)) throw malformed();
    return static_cast<int>(v);
  };
  r.delivered = integer(0) != 0;
  r.corridor_violated = integer(1) != 0;
  r.object_violated = integer(2) != 0;
  r.time_s = number(3);
  r.robot_path_m = number(4);
  r.object_path_m = number(5);
  r.movers_kind = cells[6];
  r.contacts = integer(7);
  r.min_clearance_m = cells[8].empty() ? kNaN : number(8);
  r.time_stopped_s = number(9);
  r.replans = integer(10);
  return true;
}

}  // namespace cp::eval
