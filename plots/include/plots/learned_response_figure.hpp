#pragma once
// learned_response.png of a push: what the skill learned of the object's
// response over time (telemetry's learned_* columns): the rolling axis its
// motions kept, in the world frame, beside the object's true axis when the
// caller knows it (the simulator's object model), the error between them,
// and the verdict (consistency, rail or not).
#include <span>
#include <string>
#include <vector>

#include "core/telemetry.hpp"
#include "plots/figure_files.hpp"

namespace cp::plots {

struct LearnedResponseOptions {
  std::string title = "what the skill learned of the object";
  /// rad, the object's true easy axis in its own frame (sim's easy_axis_yaw);
  /// NaN when unknown (a live push): then only the learned axis is drawn.
  double true_axis_body = kNaN;
};

/// An axis angle (rad, either way along the line) in degrees within
/// (-90, 90].
double axisDegrees(double axis_rad);

/// The learned axis in the world frame per row (object_yaw + learned_axis,
/// in degrees within (-90, 90]); NaN where either is unknown.
std::vector<double> learnedWorldAxisDegrees(std::span<const TelemetryRow> trace);

/// The learned axis' error against `true_axis_body` per row, in degrees
/// within (-90, 90] (the angle between the two lines, signed); NaN where the
/// axis is not learned yet.
std::vector<double> learnedAxisErrorDegrees(std::span<const TelemetryRow> trace, double true_axis_body);

/// Writes <stem>.png and <stem>.svg; panels without data say so.
FigureFiles writeLearnedResponseFigure(const std::filesystem::path& stem, std::span<const TelemetryRow> trace,
                                       const LearnedResponseOptions& options = {});

}  // namespace cp::plots
