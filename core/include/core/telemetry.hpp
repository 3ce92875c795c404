#pragma once
// One control tick as recorded in telemetry.csv (docs/formats.md). Unknown
// values are NaN and are written as empty cells.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace cp {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TelemetryRow {
  double t = kNaN;
  double robot_x = kNaN, robot_y = kNaN, robot_yaw = kNaN;
  double object_x = kNaN, object_y = kNaN, object_r = kNaN;
  double target_x = kNaN, target_y = kNaN;
  double alpha = kNaN, gamma = kNaN;
  double mu_alpha = kNaN, sigma_alpha = kNaN, mu_gamma = kNaN, psi_push = kNaN;
  double cmd_vx = kNaN, cmd_vy = kNaN, cmd_wz = kNaN;
  std::string state;  ///< approach | push | relocate | done | failed | stopped
  /// Milliseconds per stage of the tick (after `state`, so older readers
  /// that stop at `state` keep working).
  double t_detect_ms = kNaN, t_estimate_ms = kNaN, t_skill_ms = kNaN, t_send_ms = kNaN;
  /// The collision monitor's verdict (clear | slowdown | stop; empty where
  /// it did not run), the speed scale it applied, and the smallest gap from
  /// any mover to the robot or the object (m; empty without movers).
  std::string monitor;
  double monitor_scale = kNaN, mover_clearance = kNaN;
  /// The object's yaw as perception measures it (rad; empty where it does
  /// not), and what the skill learned of the object's response in the
  /// object's own frame (empty for a controller that learns none, and
  /// before the first pushed step): the axis its motions kept (rad, in
  /// (-pi/2, pi/2]), how consistently (0..1), and whether it is told a rail
  /// (1) or not (0). After the monitor's columns, as above.
  double object_yaw = kNaN;
  double learned_axis = kNaN, learned_consistency = kNaN, learned_rail = kNaN;
};

/// The header line of telemetry.csv, without newline.
const char* telemetryHeader();

/// Streams rows to telemetry.csv; flushes every row so a crash loses nothing.
/// A write that fails (disk full) throws cp::RuntimeFault naming the file.
class TelemetryWriter {
 public:
  explicit TelemetryWriter(const std::filesystem::path& file);
  void write(const TelemetryRow& row);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace cp
