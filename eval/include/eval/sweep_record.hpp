#pragma once
// sweep.yaml: what an eval output is the result of (docs/formats.md). Every
// option that decides its trials, the content hashes of the --config file
// and the object set, the shard K/N and the program version; rewritten with
// `complete: true`, the trial count and the CPU time measured once the
// shard's trials, summary and figures are written. `eval merge` reads it to
// check that its shards belong to one sweep and rebuilds the sweep from it.
#include <cstdint>
#include <filesystem>
#include <string>

#include "eval/sweep.hpp"

namespace cp::eval {

/// The program version recorded (the project's CMake version).
const char* programVersion();

/// FNV-1a 64 of a file's bytes as 16 hex digits (a change detector, not a
/// cryptographic hash); InputError naming the file when it cannot be read.
std::string fileHash(const std::filesystem::path& file);

struct SweepRecord {
  std::string version = programVersion();
  SweepOptions options;          ///< as given (the shard's K/N included)
  std::uint64_t trials = 0;      ///< per (controller, path, width, object), resolved
  std::string camera;            ///< resolved for --sensing vision, else empty
  double time_limit = 0.0;       ///< s, resolved
  double goal_tolerance = 0.0;   ///< m, resolved
  std::string config_hash;       ///< of the --config file; empty without one
  std::string objects_hash;      ///< of the object file, or of the drawn objects.yaml
  std::uint64_t sweep_trials = 0;  ///< every shard's
  std::uint64_t shard_trials = 0;  ///< this shard's
  bool complete = false;
  std::uint64_t trials_done = 0;
  double cpu_seconds = 0.0;          ///< the trials' (every thread)
  double figures_cpu_seconds = 0.0;  ///< the example trials re-run for the figures
  double wall_seconds = 0.0;
  std::string host;                  ///< where it ran
};

/// The record of a sweep about to run: hashes of `sweep`'s config file and
/// of its object set (`drawn_objects`: the objects.yaml written for random:N).
SweepRecord sweepRecordOf(const Sweep& sweep, const std::filesystem::path& drawn_objects);

/// `dir`/sweep.yaml, written to a temporary file and renamed (a shard killed
/// while writing leaves the previous record, never half of one).
void writeSweepRecord(const SweepRecord& record, const std::filesystem::path& dir);

/// Reads `file`; InputError naming the file and the key.
SweepRecord readSweepRecord(const std::filesystem::path& file);

/// The first key in which two records' sweeps differ, as
/// "seed: 2 against 1"; empty when they are one sweep. The shard's K, its
/// trial count, completeness, the cost, the host and the paths of the
/// config and object files (their hashes count) are not compared.
std::string sweepDifference(const SweepRecord& a, const SweepRecord& b);

/// The options to rebuild the whole sweep (shard 1/1) from a record.
SweepOptions wholeSweepOptions(const SweepRecord& record);

}  // namespace cp::eval
