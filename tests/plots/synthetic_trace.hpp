#pragma once
// A push along y = sin(x) as telemetry rows, without running the simulator:
// robot behind the object, a target point ahead, gamma oscillating around a
// drifting mu_gamma, sigma_alpha shrinking and growing again (like Fig. 7).
#include <cmath>
#include <vector>

#include "core/corridor.hpp"
#include "core/telemetry.hpp"

namespace plots_test {

inline cp::Path sinePath() {
  std::vector<cp::Vec2> pts;
  for (int i = 0; i <= 126; ++i) {
    const double x = 2.0 * M_PI * i / 126.0;
    pts.emplace_back(x, std::sin(x));
  }
  return cp::Path(pts);
}

inline cp::Corridor sineCorridor(double width = 1.6) { return cp::Corridor(sinePath(), width, 0.23, 0.12); }

inline std::vector<cp::TelemetryRow> sineTrace(int ticks = 600, double dt = 1.0 / 30.0) {
  std::vector<cp::TelemetryRow> rows;
  for (int k = 0; k < ticks; ++k) {
    const double s = static_cast<double>(k) / std::max(1, ticks - 1);
    const double x = 2.0 * M_PI * s;
    cp::TelemetryRow r;
    r.t = 12.0 + k * dt;  // a trace need not start at 0
    r.object_x = x;
    r.object_y = std::sin(x) + 0.05 * std::sin(7 * x);
    r.object_r = 0.12;
    const double heading = std::atan2(std::cos(x), 1.0);
    r.robot_x = r.object_x - 0.36 * std::cos(heading);
    r.robot_y = r.object_y - 0.36 * std::sin(heading);
    r.robot_yaw = heading;
    r.target_x = std::min(2.0 * M_PI, x + 0.6);
    r.target_y = std::sin(r.target_x);
    r.alpha = M_PI + 0.2 * std::sin(11 * x);
    r.gamma = 0.08 * std::sin(5 * x) + 0.03;
    r.mu_alpha = M_PI + 0.15 * std::sin(x);
    r.sigma_alpha = 0.9 - 0.5 * std::sin(M_PI * s);
    r.mu_gamma = 0.03 * s;
    r.psi_push = std::exp(-std::pow(r.alpha - r.mu_alpha, 2) / (2 * r.sigma_alpha * r.sigma_alpha));
    const double v = 0.15 / (1 + std::abs(r.mu_gamma));
    r.cmd_vx = v * std::cos(0.3 * std::sin(3 * x));
    r.cmd_vy = v * std::sin(0.3 * std::sin(3 * x));
    r.cmd_wz = 0.0;
    r.state = r.psi_push > 0.5 ? "push" : "relocate";
    rows.push_back(r);
  }
  return rows;
}

}  // namespace plots_test
