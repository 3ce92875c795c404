#pragma once
// The figures of a push and of an evaluation, after the paper's Fig. 6-9.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "core/corridor.hpp"
#include "core/telemetry.hpp"

namespace cp::eval {

/// Corridor, path, robot (blue) and object (red) trajectories, target
/// points (green), start and end discs — like Fig. 6.
cv::Mat trajectoryFigure(const Corridor& corridor, const std::vector<TelemetryRow>& trace, const std::string& title);

/// psi_push(alpha) at four moments of a push, from the adapted mu_alpha and
/// sigma_alpha — like Fig. 7 (right). alpha on [0, 2 pi) so the prior at pi is whole.
cv::Mat activationFigure(const std::vector<TelemetryRow>& trace);

/// Speed |u|, gamma and psi_push over time — like Fig. 9 (bottom).
cv::Mat signalsFigure(const std::vector<TelemetryRow>& trace, const std::string& title);

/// Side by side at a common height (figures of different sizes).
cv::Mat sideBySide(const std::vector<cv::Mat>& images);
/// One above the other at a common width.
cv::Mat stacked(const std::vector<cv::Mat>& images);

}  // namespace cp::eval
