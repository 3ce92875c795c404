#include "eval/sweep_cost.hpp"

#include <time.h>

#include <cstdio>

namespace cp::eval {

double cpuSecondsPerTrial(const TrialConfig& cfg) {
  // CPU-s per trial, bench/eval/README.md "Cost of a trial" (the 2-core
  // x86-64 VM, shared with builds; --jobs 1, user + system time / trials).
  // perfect and noisy: the 352 trials of `--trials 1` (26.2 and 26.3 CPU-s).
  if (cfg.sensing == "perfect") return 0.074;
  if (cfg.sensing == "noisy") return 0.075;
  // overhead: 36 trials of `--widths 1.4 --trials 1` (ours and paper, both
  // paths, the 11 objects): 490 CPU-s, 42 s simulated per trial. The cost
  // follows the simulated time (0.30 CPU-s per simulated second overhead,
  // 0.26 onboard, 0.53 both, on the same 4 trials), so onboard and both
  // are the overhead's per-trial cost scaled by those ratios.
  if (cfg.vision.camera == "onboard") return 11.0;
  if (cfg.vision.camera == "both") return 23.0;
  return 13.0;
}

std::string costEstimateText(std::uint64_t trials, const TrialConfig& cfg) {
  const double per = cpuSecondsPerTrial(cfg);
  const std::string mode =
      cfg.sensing == "vision" ? "sensing vision, camera " + cfg.vision.camera : "sensing " + cfg.sensing;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%llu trials, estimated %.2f CPU-hours (%.3g CPU-s per trial, %s)",
                static_cast<unsigned long long>(trials), per * static_cast<double>(trials) / 3600.0, per,
                mode.c_str());
  return buf;
}

std::string costEstimateMarkdown(std::uint64_t trials, const TrialConfig& cfg) {
  return "## Cost\n\nBefore the run: " + costEstimateText(trials, cfg) +
         ", from the CPU time a trial took per sensing mode (bench/eval/README.md). The CPU time measured is in "
         "sweep.yaml (cpu_seconds) and the log.\n\n";
}

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace cp::eval
