#pragma once
// trials_exact.csv: per trial, in the order of trials.csv, the values
// summary.md is computed from, exact (%.17g reads back as the same double;
// trials.csv rounds times and paths to the millimetre). `eval merge` tallies
// the shards' rows in the order of the whole sweep, so its summary.md is the
// one the whole sweep run at once writes, medians and samples included.
#include <filesystem>
#include <fstream>
#include <string>

#include "eval/trial_runner.hpp"

namespace cp::eval {

class ExactTrialsWriter {
 public:
  /// Creates (truncates) `file` with its header; InputError naming it when it cannot.
  explicit ExactTrialsWriter(const std::filesystem::path& file);
  /// One flushed row; RuntimeFault naming the file when it cannot be written.
  void append(const TrialResult& r);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

class ExactTrialsReader {
 public:
  /// InputError naming `file` when it is missing or its header is not ours.
  explicit ExactTrialsReader(const std::filesystem::path& file);
  /// The next row into `r` (delivered, corridor_violated, object_violated,
  /// time_s, robot_path_m, object_path_m); false at the end. InputError
  /// naming the file and the line for a malformed row.
  bool next(TrialResult& r);
  std::uint64_t rowsRead() const { return rows_; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t rows_ = 0;
};

}  // namespace cp::eval
