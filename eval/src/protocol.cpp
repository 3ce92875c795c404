#include "eval/protocol.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "core/angles.hpp"
#include "core/errors.hpp"

namespace cp::eval {

ProtocolPreset protocolPreset(const std::string& name) {
  ProtocolPreset p;
  p.name = name;
  if (name == "ours") return p;
  if (name == "paper") {
    p.trials = 5;
    p.beside_fraction = 0.0;
    p.objects_file = "objects_paper.yaml";
    return p;
  }
  throw InputError("--protocol: unknown protocol '" + name + "' (ours, paper)");
}

cp::Path protocolPath(const std::string& name, double spacing) {
  std::vector<Vec2> pts;
  if (name == "straight") {
    pts = {{0.0, 0.0}, {kPi, 0.0}};
  } else if (name == "sine") {
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      const double x = 2.0 * kPi * i / n;
      pts.emplace_back(x, std::sin(x));
    }
  } else if (name == "sine_demo") {
    // The sine the authors' code ships as its demo path (pushing.cpp at
    // 0389e04, demo_path 3): y = 0.8 sin(2x), x in [0, pi], there turned by
    // -45 deg, which an obstacle-free floor does not notice.
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      const double x = kPi * i / n;
      pts.emplace_back(x, 0.8 * std::sin(2.0 * x));
    }
  } else {
    throw InputError("--paths: unknown path '" + name + "' (straight, sine, sine_demo)");
  }
  return cp::Path(pts).resampled(spacing);
}

namespace {
// splitmix64: a well-mixed seed from a running hash.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
std::uint64_t hashString(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) h = mix(h ^ c);
  return h;
}
}  // namespace

TrialPlan::TrialPlan(const ProtocolOptions& o, const std::vector<std::string>& all_objects)
    : opts_(o), objects_(o.objects.empty() ? all_objects : o.objects) {
  if (o.trials <= 0) throw InputError("--trials must be > 0 (got " + std::to_string(o.trials) + ")");
  for (double w : o.widths)
    if (!(w > 0.0) || !std::isfinite(w)) throw InputError("--widths: width must be > 0 (got " + std::to_string(w) + ")");
  for (const auto& p : o.paths) protocolPath(p);  // validates the name
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
    throw InputError("--shard: need 1 <= K <= N");
  total_ = static_cast<std::uint64_t>(o.controllers.size()) * o.paths.size() * o.widths.size() * objects_.size() *
           static_cast<std::uint64_t>(o.trials);
  const auto k = static_cast<std::uint64_t>(o.shard_index - 1), n = static_cast<std::uint64_t>(o.shard_count);
  size_ = total_ > k ? (total_ - k + n - 1) / n : 0;
}

TrialSpec TrialPlan::specOf(std::uint64_t g) const {
  const auto take = [&g](std::size_t n) {
    const std::size_t i = static_cast<std::size_t>(g % n);
    g /= n;
    return i;
  };
  const int t = static_cast<int>(take(static_cast<std::size_t>(opts_.trials)));
  const std::string& object = objects_[take(objects_.size())];
  const double width = opts_.widths[take(opts_.widths.size())];
  const std::string& path = opts_.paths[take(opts_.paths.size())];
  const std::string& controller = opts_.controllers[take(opts_.controllers.size())];
  std::uint64_t h = mix(opts_.seed);
  h = hashString(h, path);
  h = mix(h ^ static_cast<std::uint64_t>(std::llround(width * 1000.0)));
  h = hashString(h, object);
  h = mix(h ^ static_cast<std::uint64_t>(t));
  return {controller, path, width, object, t, h & 0xffffffffffffULL};
}

TrialSpec TrialPlan::at(std::uint64_t i) const {
  return specOf(static_cast<std::uint64_t>(opts_.shard_index - 1) + i * static_cast<std::uint64_t>(opts_.shard_count));
}

std::optional<TrialSpec> TrialPlan::find(std::size_t c, std::size_t p, std::size_t w, std::size_t o, int trial) const {
  if (c >= opts_.controllers.size() || p >= opts_.paths.size() || w >= opts_.widths.size() ||
      o >= objects_.size() || trial < 0 || trial >= opts_.trials)
    return std::nullopt;
  std::uint64_t g = c;
  g = g * opts_.paths.size() + p;
  g = g * opts_.widths.size() + w;
  g = g * objects_.size() + o;
  g = g * static_cast<std::uint64_t>(opts_.trials) + static_cast<std::uint64_t>(trial);
  if (g % static_cast<std::uint64_t>(opts_.shard_count) != static_cast<std::uint64_t>(opts_.shard_index - 1))
    return std::nullopt;
  return specOf(g);
}

std::vector<TrialSpec> expandTrials(const ProtocolOptions& o, const std::vector<std::string>& all_objects) {
  const TrialPlan plan(o, all_objects);
  std::vector<TrialSpec> out;
  out.reserve(static_cast<std::size_t>(plan.size()));
  for (std::uint64_t i = 0; i < plan.size(); ++i) out.push_back(plan.at(i));
  return out;
}

void requireWidthsHoldRobot(const std::vector<double>& widths, double robot_radius) {
  for (double w : widths) {
    std::ostringstream msg;
    if (!std::isfinite(w) || w > kMaxCorridorWidth) {
      msg << "--widths: " << w << " m is outside (0, " << kMaxCorridorWidth << "] m";
      throw InputError(msg.str());
    }
    if (w < 2.0 * robot_radius) {
      msg << "--widths: " << w << " m is narrower than the robot (diameter " << 2.0 * robot_radius
          << " m): its disc would be past the corridor edge in every trial";
      throw InputError(msg.str());
    }
  }
}

void parseShard(const std::string& text, int& k, int& n) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("k");
    const std::string rest = text.substr(slash + 1);
    n = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("n");
  } catch (const std::exception&) {
    throw InputError("--shard: expected K/N, got '" + text + "'");
  }
  if (n < 1 || k < 1 || k > n) throw InputError("--shard: need 1 <= K <= N, got '" + text + "'");
}

}  // namespace cp::eval
