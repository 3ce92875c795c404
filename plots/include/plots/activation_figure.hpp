#pragma once
// activation.png (the paper's Fig. 7, right): psi_push over alpha at four
// moments t1 < t2 < t3 < t4 of a push, from the adapted mu_alpha and
// sigma_alpha. alpha on [0, 2 pi] so that the prior at pi is whole.
#include <cstddef>
#include <span>
#include <vector>

#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

/// Indices of `count` rows spread evenly (first to last) over the rows whose
/// mu_alpha and sigma_alpha are known, up to their last change (a frozen tail
/// after the push adds nothing); in time order, fewer when fewer qualify.
std::vector<std::size_t> activationSnapshots(std::span<const TelemetryRow> trace, std::size_t count = 4);

FigureFiles writeActivationFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace);

}  // namespace cp::plots
