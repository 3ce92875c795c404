#pragma once
// One trial in lockstep: the simulated world, a sensing model, one
// controller, a corridor around a protocol path, as fast as the CPU allows.
#include <string>
#include <vector>

#include "control/params.hpp"
#include "core/telemetry.hpp"
#include "eval/protocol.hpp"
#include "sim/object_set.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

namespace cp::eval {

/// The skill stops at this fraction of the judge's goal tolerance, so that
/// sensing noise and latency do not turn its "done" into a near miss. Used
/// by the evaluation and by the live loop's scene defaults alike.
constexpr double kSkillStopFraction = 0.6;

struct TrialConfig {
  TrialConfig();
  control::SkillParams skill;       ///< controller parameters (V_max, its own stop tolerance, timeouts)
  /// m, the judge's tolerance: delivered when the true object centre ends
  /// this close to the goal (the skill stops at its own, smaller tolerance,
  /// so that sensing noise and latency do not turn a delivery into a miss).
  double goal_tolerance = 0.1;
  sim::WorldParams world;           ///< robot disc, base limits, physics step
  std::string sensing = "noisy";    ///< perfect | noisy
  sim::NoiseParams noise;           ///< for sensing = noisy
  double control_dt = 1.0 / 30.0;   ///< controller period (a 30 Hz camera), seconds
  /// s: a target unseen for longer counts as not visible to the skill; a
  /// shorter dropout keeps the last estimate, as the live loop's estimator
  /// does (the live loop's safety layer stops the robot at the same age).
  double stale_timeout = 0.3;
  double time_limit = 240.0;        ///< seconds of simulated time before a trial fails
  double start_gap = 0.08;          ///< free space between robot and object discs at the start, metres
  double start_jitter = 0.05;       ///< uniform +- jitter of the object's start across the path, metres
  double beside_fraction = 0.4;     ///< share of trials that start with the robot beside the object
  double beside_angle = 1.05;       ///< rad off the behind direction for a "beside" start (+- 0.25 jitter)
  bool record_trace = false;        ///< keep one TelemetryRow per tick (for plots)
};

struct TrialResult {
  TrialSpec spec;
  bool delivered = false;          ///< object centre within goal tolerance of the goal at the end
  bool corridor_violated = false;  ///< robot or object disc crossed the corridor edge
  bool success() const { return delivered && !corridor_violated; }
  double time_s = 0.0;
  double robot_path_m = 0.0;
  double object_path_m = 0.0;
  double final_error_m = 0.0;
  double max_violation_m = 0.0;    ///< deepest excursion past the corridor edge (0 if none)
  std::string end_state;           ///< done | failed
  std::string reason;              ///< why the controller stopped
  std::vector<cp::TelemetryRow> trace;  ///< when record_trace (true poses, controller internals)
};

/// Runs one trial. Deterministic for a given spec (seed) and config.
TrialResult runTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg);

}  // namespace cp::eval
