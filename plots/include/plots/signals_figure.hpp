#pragma once
// signals.png of a push (after the paper's Fig. 9, bottom): commanded speed
// |u| with the speed V of Eq. 7, gamma with its learnt mean mu_gamma, and
// psi_push, over time.
#include <span>
#include <string>

#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

struct SignalsOptions {
  std::string title = "push";
  /// V_max of Eq. 7 [m/s]; when finite, V = V_max / (1 + |mu_gamma|) is drawn
  /// beside the commanded speed.
  double v_max = kNaN;
};

FigureFiles writeSignalsFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace,
                               const SignalsOptions& options = {});

}  // namespace cp::plots
