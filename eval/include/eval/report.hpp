#pragma once
// The tables of an evaluation: trials.csv (one row per trial) and
// summary.md (the paper's Table I per controller, plus delivery-only rates).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "eval/tally.hpp"
#include "eval/trial_runner.hpp"

namespace cp::eval {

/// Table I of the paper (real robot): success rate in percent for a path
/// (straight, sine) and width (1.8, 1.6, 1.4 m); -1 where it gives none.
double paperTableI(const std::string& path, double width);

/// trials.csv as the trials finish: the header when opened, then one row
/// per append(), flushed at once, so the file grows while a sweep runs and a
/// killed sweep keeps every trial it finished.
class TrialsCsvWriter {
 public:
  /// Creates (truncates) `file` and writes the header; InputError naming it when it cannot.
  explicit TrialsCsvWriter(const std::filesystem::path& file);
  /// RuntimeFault naming the file when the row cannot be written (a full disk).
  void append(const TrialResult& r);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

void writeTrialsCsv(const std::vector<TrialResult>& results, const std::filesystem::path& file);

/// Rate of a predicate over the results of one (controller, path, width) cell; NaN when empty.
struct CellRates {
  int trials = 0;
  int success = 0;
  int delivered = 0;
  int success_object_only = 0;  ///< delivered and the object's disc never left the corridor
};

struct SummaryOptions {
  std::string protocol = "ours";  ///< named in the title (ours | paper)
  double v_max = 0.15;            ///< m/s, for the time ratio's ideal time path length / V_max
  /// Markdown placed after the controllers' sections, before the paper's
  /// Table I (eval: ClassTally::markdown(), the tables per object class).
  std::string sections;
};

/// Efficiency of one cell, over its delivered trials (NaN when none):
/// the median of time / (path length / V_max) and of robot path / object path.
struct CellEfficiency {
  int delivered = 0;
  double time_ratio = 0.0;
  double path_ratio = 0.0;
};
CellEfficiency cellEfficiency(const std::vector<const TrialResult*>& cell, double path_length, double v_max);
/// The same from a tallied cell (its bounded samples).
CellEfficiency cellEfficiency(const TallyCell& cell, double path_length, double v_max);

/// Markdown summary: per controller, success rates (rows: paths, columns:
/// widths), delivery-only rates and efficiency, then the paper's Table I for reference.
std::string summaryMarkdown(const EvalTally& tally, const SummaryOptions& opts = {});
std::string summaryMarkdown(const std::vector<TrialResult>& results, const SummaryOptions& opts = {});
void writeSummary(const EvalTally& tally, const std::filesystem::path& file, const SummaryOptions& opts = {});

}  // namespace cp::eval
