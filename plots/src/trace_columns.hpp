#pragma once
// Columns of a telemetry trace as plain vectors, for plotting.
#include <span>
#include <vector>

#include "core/telemetry.hpp"
#include "panel.hpp"

namespace cp::plots::detail {

/// t minus the first finite t (so a push starts at 0 s); NaN stays NaN.
std::vector<double> relativeTimes(std::span<const TelemetryRow> trace);

/// The span of those times as a panel's x range (0..1 s when none is finite).
Range timeSpan(std::span<const double> t);

/// One field of every row, e.g. column(trace, &TelemetryRow::gamma).
std::vector<double> column(std::span<const TelemetryRow> trace, double TelemetryRow::*field);

/// Commanded speed |u| = |(cmd_vx, cmd_vy)| [m/s].
std::vector<double> commandedSpeeds(std::span<const TelemetryRow> trace);

/// The speed of Eq. 7, V_max / (1 + |mu_gamma|), per row [m/s].
std::vector<double> modulatedSpeeds(std::span<const TelemetryRow> trace, double v_max);

}  // namespace cp::plots::detail
