#include "eval/sweep_record.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "pipeline/scene.hpp"

namespace cp::eval {

namespace {

/// A YAML double-quoted string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// The shortest decimal that reads back as the same double.
std::string exact(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string list(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
  return out + "]";
}

std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + exact(v[i]);
  return out + "]";
}

/// The keys that decide the trials, in the order of sweep.yaml.
std::vector<std::pair<std::string, std::string>> identityOf(const SweepRecord& r) {
  const SweepOptions& o = r.options;
  return {{"version", quoted(r.version)},
          {"protocol", quoted(o.protocol)},
          {"controllers", list(o.controllers)},
          {"paths", list(o.paths)},
          {"widths", list(o.widths)},
          {"objects", quoted(o.objects)},
          {"object_seed", o.object_seed ? std::to_string(*o.object_seed) : "\"\""},
          {"objects_hash", quoted(r.objects_hash)},
          {"trials", std::to_string(r.trials)},
          {"seed", std::to_string(o.seed)},
          {"sensing", quoted(o.sensing)},
          {"camera", quoted(r.camera)},
          {"movers", quoted(o.movers)},
          {"time_limit", exact(r.time_limit)},
          {"goal_tolerance", exact(r.goal_tolerance)},
          {"config_hash", quoted(r.config_hash)},
          {"shard_count", std::to_string(o.shard_count)},
          {"sweep_trials", std::to_string(r.sweep_trials)}};
}

}  // namespace

const char* programVersion() { return CP_VERSION; }

std::string fileHash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  char buf[1 << 14];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) h = (h ^ static_cast<unsigned char>(buf[i])) * 0x100000001b3ULL;
    if (!in) break;
  }
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

SweepRecord sweepRecordOf(const Sweep& s, const std::filesystem::path& drawn_objects) {
  SweepRecord r;
  r.options = s.options;
  if (!r.options.config.empty()) r.options.config = std::filesystem::absolute(r.options.config).string();
  r.trials = static_cast<std::uint64_t>(s.protocol.trials);
  r.camera = s.trial.sensing == "vision" ? s.trial.vision.camera : "";
  r.time_limit = s.trial.time_limit;
  r.goal_tolerance = s.trial.scene.goal_tolerance;
  if (!s.options.config.empty()) r.config_hash = fileHash(s.options.config);
  const std::filesystem::path objects_file =
      s.chosen.drawn ? drawn_objects
                     : (s.options.objects_file.empty() ? pipeline::dataDir() / s.preset.objects_file
                                                       : std::filesystem::path(s.options.objects_file));
  r.objects_hash = fileHash(objects_file);
  ProtocolOptions whole = s.protocol;
  whole.shard_index = whole.shard_count = 1;
  r.sweep_trials = TrialPlan(whole, s.names).size();
  r.shard_trials = s.plan().size();
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  r.host = host;
  return r;
}

void writeSweepRecord(const SweepRecord& r, const std::filesystem::path& dir) {
  std::ostringstream y;
  y << "# corridor_push eval: the sweep this folder holds (docs/formats.md, sweep.yaml)\n";
  for (const auto& [key, value] : identityOf(r)) y << key << ": " << value << "\n";
  y << "shard_index: " << r.options.shard_index << "\n"
    << "shard_trials: " << r.shard_trials << "\n"
    << "config: " << quoted(r.options.config) << "\n"
    << "objects_file: " << quoted(r.options.objects_file) << "\n"
    << "host: " << quoted(r.host) << "\n"
    << "complete: " << (r.complete ? "true" : "false") << "\n"
    << "trials_done: " << r.trials_done << "\n"
    << "cpu_seconds: " << exact(r.cpu_seconds) << "\n"
    << "figures_cpu_seconds: " << exact(r.figures_cpu_seconds) << "\n"
    << "wall_seconds: " << exact(r.wall_seconds) << "\n";
  // A sweep that cannot record itself fails at run time (exit 3), as a trial's row does.
  try {
    writeFileAtomically(dir / "sweep.yaml", y.str());
  } catch (const InputError& e) {
    throw RuntimeFault(e.what());
  }
}

SweepRecord readSweepRecord(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": missing (not an eval output folder)");
  const YamlReader y = YamlReader::fromFile(file);
  SweepRecord r;
  SweepOptions& o = r.options;
  r.version = y.get<std::string>("version");
  o.protocol = y.get<std::string>("protocol");
  o.controllers = y.get<std::vector<std::string>>("controllers");
  o.paths = y.get<std::vector<std::string>>("paths");
  o.widths = y.get<std::vector<double>>("widths");
  o.objects = y.get<std::string>("objects");
  const std::string object_seed = y.get<std::string>("object_seed");
  if (!object_seed.empty()) o.object_seed = y.get<std::uint64_t>("object_seed");
  r.objects_hash = y.get<std::string>("objects_hash");
  r.trials = y.get<std::uint64_t>("trials");
  if (r.trials < 1 || r.trials > 1000000000ULL) y.fail("trials", "must be in [1, 1e9]");
  o.trials = static_cast<int>(r.trials);
  o.seed = y.get<std::uint64_t>("seed");
  o.sensing = y.get<std::string>("sensing");
  r.camera = y.get<std::string>("camera");
  if (!r.camera.empty()) o.camera = r.camera;
  o.movers = y.get<std::string>("movers", "");  // a folder written before --movers has none
  r.time_limit = y.number("time_limit", 1e-9, 1e9);
  r.goal_tolerance = y.number("goal_tolerance", 1e-9, 1e9);
  o.time_limit = r.time_limit;
  o.goal_tolerance = r.goal_tolerance;
  r.config_hash = y.get<std::string>("config_hash");
  o.shard_count = static_cast<int>(y.number("shard_count", 1, 1e9));
  r.sweep_trials = y.get<std::uint64_t>("sweep_trials");
  o.shard_index = static_cast<int>(y.number("shard_index", 1, o.shard_count));
  r.shard_trials = y.get<std::uint64_t>("shard_trials");
  o.config = y.get<std::string>("config");
  o.objects_file = y.get<std::string>("objects_file");
  r.host = y.get<std::string>("host", "");
  r.complete = y.get<bool>("complete");
  r.trials_done = y.get<std::uint64_t>("trials_done");
  r.cpu_seconds = y.number("cpu_seconds", 0, 1e12);
  r.figures_cpu_seconds = y.number("figures_cpu_seconds", 0, 1e12);
  r.wall_seconds = y.number("wall_seconds", 0, 1e12);
  return r;
}

std::string sweepDifference(const SweepRecord& a, const SweepRecord& b) {
  const auto ka = identityOf(a), kb = identityOf(b);
  for (std::size_t i = 0; i < ka.size(); ++i)
    if (ka[i].second != kb[i].second) return ka[i].first + ": " + ka[i].second + " against " + kb[i].second;
  return {};
}

SweepOptions wholeSweepOptions(const SweepRecord& r) {
  SweepOptions o = r.options;
  o.shard_index = o.shard_count = 1;
  return o;
}

}  // namespace cp::eval
