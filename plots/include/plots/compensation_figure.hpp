#pragma once
// The paper's Fig. 9: the same trial with and without the compensation term
// (Eq. 6). Top: both trajectories; bottom: gamma over time for both, and the
// speed of both with V of Eq. 7.
#include <span>

#include "core/corridor.hpp"
#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

FigureFiles writeCompensationFigure(const std::filesystem::path& stem, const Corridor& corridor,
                                    std::span<const TelemetryRow> with_compensation,
                                    std::span<const TelemetryRow> without_compensation, double v_max);

}  // namespace cp::plots
