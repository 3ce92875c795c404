#pragma once
// The paper's experimental protocol (Sec. VI, Table I): synthetic paths
// (straight, sine), corridor widths, every object, N seeded trials each, for
// every controller. A trial is fully determined by its TrialSpec.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/path.hpp"

namespace cp::eval {

struct TrialSpec {
  std::string controller;  ///< control::makeController name
  std::string path;        ///< straight | sine
  double width = 1.6;      ///< corridor width w, metres
  std::string object;      ///< sim object name (data/objects.yaml)
  int trial = 0;           ///< index within (controller, path, width, object)
  std::uint64_t seed = 0;  ///< derived from the base seed and the trial's identity
};

struct ProtocolOptions {
  std::vector<std::string> controllers{"paper"};
  std::vector<std::string> paths{"straight", "sine"};
  std::vector<double> widths{1.8, 1.6, 1.4, 1.0};
  std::vector<std::string> objects;  ///< empty = all
  int trials = 5;
  std::uint64_t seed = 1;
  int shard_index = 1;  ///< K of --shard K/N, 1-based
  int shard_count = 1;  ///< N of --shard K/N
};

/// Which protocol a sweep follows. `ours` (the default) is the harder one:
/// 40 % of the trials start with the robot beside the object, the larger
/// objects of data/objects.yaml. `paper` is like Sec. VI: 5 trials per object
/// and path (and width), the robot always starting behind the object, the
/// five objects of the paper's sizes (data/objects_paper.yaml, radii 0.06-0.12 m).
struct ProtocolPreset {
  std::string name = "ours";
  int trials = 5;                   ///< per (path, width, object) unless --trials says otherwise
  double beside_fraction = 0.4;     ///< share of trials starting with the robot beside the object
  std::string objects_file = "objects.yaml";  ///< in the data directory, unless --objects-file
};

/// "ours" | "paper"; InputError naming --protocol otherwise.
ProtocolPreset protocolPreset(const std::string& name);

/// The synthetic paths of the paper: "straight" from (0,0) to (pi,0);
/// "sine" y = sin(x), x in [0, 2 pi]; "sine_demo" the authors' code's demo
/// sine y = 0.8 sin(2x), x in [0, pi] (the shorter, tighter sine their
/// robot may have run; bench/eval/README.md measures both). Resampled to `spacing`. InputError for another name.
cp::Path protocolPath(const std::string& name, double spacing = 0.05);

/// The trials of the protocol restricted to one shard, computed on demand:
/// a sweep of any size costs the memory of its options, not of its trials
/// (100 million TrialSpecs would be ~10 GB). Order: controller, path, width,
/// object, trial (the innermost). The seed of a trial depends on (path,
/// width, object, trial) and the base seed only, so every controller meets
/// exactly the same variations.
class TrialPlan {
 public:
  /// InputError for --trials <= 0, a width not finite or <= 0, an unknown path.
  TrialPlan(const ProtocolOptions& opts, const std::vector<std::string>& all_objects);
  /// Trials of this shard.
  std::uint64_t size() const { return size_; }
  /// The i-th trial of this shard (i < size()).
  TrialSpec at(std::uint64_t i) const;
  /// Trial `trial` of (controllers[c], paths[p], widths[w], objects[o]) when
  /// it belongs to this shard.
  std::optional<TrialSpec> find(std::size_t c, std::size_t p, std::size_t w, std::size_t o, int trial) const;
  const ProtocolOptions& options() const { return opts_; }
  /// The objects swept: the options' or, when they name none, all.
  const std::vector<std::string>& objects() const { return objects_; }

 private:
  TrialSpec specOf(std::uint64_t global) const;
  ProtocolOptions opts_;
  std::vector<std::string> objects_;
  std::uint64_t total_ = 0;  ///< trials of every shard
  std::uint64_t size_ = 0;
};

/// Every trial of the plan in a vector (small sweeps and tests; eval streams a TrialPlan).
std::vector<TrialSpec> expandTrials(const ProtocolOptions& opts, const std::vector<std::string>& all_objects);

/// m: the widest corridor a sweep may ask for (the protocol's are 1.0-1.8 m;
/// beyond this a typo, and the overhead view of the path would not hold it).
constexpr double kMaxCorridorWidth = 20.0;

/// A corridor narrower than the robot's disc has the disc past its edge in
/// every trial (nothing the controller does could count): InputError naming
/// --widths, the width and the robot's diameter, also for a width above
/// kMaxCorridorWidth.
void requireWidthsHoldRobot(const std::vector<double>& widths, double robot_radius);

/// Parses "K/N" (1 <= K <= N); InputError naming the value otherwise.
void parseShard(const std::string& text, int& k, int& n);

}  // namespace cp::eval
