#pragma once
// eval merge: the outputs of the shards of one sweep (eval --shard K/N, each
// in its own folder) put together as the whole sweep run at once would have
// written them: trials.csv in the whole sweep's order (byte for byte), the
// same summary.md, every figure (the example trials re-run from the sweep
// rebuilt out of sweep.yaml) and a sweep.yaml of shard 1/1 with the shards'
// CPU time summed.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace cp::eval {

struct MergeOptions {
  std::filesystem::path out;
  std::vector<std::filesystem::path> shards;  ///< one folder per shard, in any order
  bool figures = true;
};

struct MergeOutcome {
  std::uint64_t trials = 0;
  int shards = 0;
  double cpu_seconds = 0.0;  ///< the shards' trials, summed
};

/// Refuses (InputError naming the folder, exit 2) a folder without
/// sweep.yaml, an incomplete shard, a shard of another sweep (naming the
/// first key that differs), a shard given twice, a missing shard, a
/// trials.csv or trials_exact.csv with rows missing, extra or out of place,
/// and a config or object file changed since the shards ran. Nothing is
/// written before every check of sweep.yaml passed.
MergeOutcome mergeShards(const MergeOptions& options);

}  // namespace cp::eval
