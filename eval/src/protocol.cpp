#include "eval/protocol.hpp"

#include <cmath>
#include <functional>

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

std::vector<TrialSpec> expandTrials(const ProtocolOptions& o, const std::vector<std::string>& all_objects) {
  if (o.trials <= 0) throw InputError("--trials must be > 0 (got " + std::to_string(o.trials) + ")");
  for (double w : o.widths)
    if (!(w > 0.0) || !std::isfinite(w)) throw InputError("--widths: width must be > 0 (got " + std::to_string(w) + ")");
  for (const auto& p : o.paths) protocolPath(p);  // validates the name
  const std::vector<std::string>& objects = o.objects.empty() ? all_objects : o.objects;
  std::vector<TrialSpec> out;
  std::size_t index = 0;
  for (const auto& controller : o.controllers)
    for (const auto& path : o.paths)
      for (double width : o.widths)
        for (const auto& object : objects)
          for (int t = 0; t < o.trials; ++t, ++index) {
            if (static_cast<int>(index % static_cast<std::size_t>(o.shard_count)) != o.shard_index - 1) continue;
            std::uint64_t h = mix(o.seed);
            h = hashString(h, path);
            h = mix(h ^ static_cast<std::uint64_t>(std::llround(width * 1000.0)));
            h = hashString(h, object);
            h = mix(h ^ static_cast<std::uint64_t>(t));
            out.push_back({controller, path, width, object, t, h & 0xffffffffffffULL});
          }
  return out;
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
