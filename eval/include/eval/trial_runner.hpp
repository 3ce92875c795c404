#pragma once
// One trial of the protocol: the simulated world, a sensing model (or the
// rendered camera and the real perception), one controller, a corridor
// around a protocol path — run through the pipeline's session, tick and
// safety layer, exactly as the robot runs, only in lockstep and as fast as
// the CPU allows.
#include <filesystem>
#include <string>
#include <vector>

#include "control/params.hpp"
#include "core/telemetry.hpp"
#include "eval/protocol.hpp"
#include "eval/vision_rig.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"
#include "robot_io/collision_monitor.hpp"
#include "robot_io/safety_layer.hpp"
#include "sim/mover_contacts.hpp"
#include "sim/object_set.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

namespace cp::eval {

using pipeline::kSkillStopFraction;

struct TrialConfig {
  TrialConfig();
  /// The sweep's scene (eval --config, with its `eval:` mapping applied:
  /// sweep_scene.hpp; without --config a default Scene with the skill's scene
  /// defaults). Every trial's session comes from it through
  /// pipeline::sessionSetup, as `sim`'s does: the skill (`controller:`, V_max,
  /// its own stop tolerance), the judge's `goal_tolerance`, the safety layer
  /// (`robot.safety`; its state_timeout is the staleness limit: an older
  /// object fix is not visible to the skill), the collision monitor, the
  /// cameras' latency and rate, sim.render.
  pipeline::Scene scene;
  /// The trial's world (eval.world; by default the scene's sim.world, with
  /// its robot disc robot.radius): robot disc, base limits, physics step.
  sim::WorldParams world;
  std::string sensing = "noisy";    ///< perfect | noisy | vision
  sim::NoiseParams noise;           ///< for sensing = noisy (eval.noise; by default the scene's sim.noise)
  VisionTrialSetup vision;          ///< for sensing = vision: which cameras (vision_rig.hpp)
  double control_dt = 1.0 / 30.0;   ///< controller period (eval.control_dt; by default 1 / sim.control_rate), s
  double time_limit = 240.0;        ///< seconds of simulated time before a trial fails
  double settle_time = 2.0;         ///< s the world runs stopped before the final error is taken
  double start_gap = 0.08;          ///< free space between robot and object discs at the start, metres
  double start_jitter = 0.05;       ///< uniform +- jitter of the object's start across the path, metres
  double beside_fraction = 0.4;     ///< share of trials that start with the robot beside the object
  double beside_angle = 1.05;       ///< rad off the behind direction for a "beside" start (+- 0.25 jitter)
  bool record_trace = false;        ///< keep one TelemetryRow per tick (for plots)
  /// --movers: people added to each trial (eval/mover_scenarios.hpp:
  /// crossing | oncoming | standing | beside | mixed); empty: none.
  std::string movers;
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
  /// The judge's variant that looks at the object's disc only, reported
  /// beside the paper's criterion (robot or object), never instead of it.
  bool object_violated = false;
  bool successObjectOnly() const { return delivered && !object_violated; }
  std::string end_state;           ///< done | failed
  std::string reason;              ///< why the controller stopped
  /// Mean distance of the estimates from the ground truth over the ticks
  /// that had one (m): how well the sensing saw the trial. NaN: no estimate.
  double robot_estimate_error_m = kNaN;
  double object_estimate_error_m = kNaN;
  /// Mean age of the object's estimate (s since the exposure of its last
  /// fix) over the same ticks: what a camera's latency adds to.
  double object_estimate_age_s = kNaN;
  std::vector<cp::TelemetryRow> trace;  ///< when record_trace (estimates, controller internals)
  /// With --movers: the kind drawn for this trial, the contacts (a mover
  /// within kContactTolerance of the robot or the object while that one
  /// moves towards it, counted once per approach), the smallest true gap
  /// between a mover and the robot or object (m; NaN without movers), the
  /// seconds the collision monitor held the push stopped, and the replans.
  std::string movers_kind;
  int contacts = 0;
  double min_clearance_m = kNaN;
  double time_stopped_s = 0.0;
  int replans = 0;
};

/// m: a mover this close to the robot or the object while that one moves
/// towards it is a contact (sim/mover_contacts.hpp).
using sim::kContactTolerance;

/// The session of a trial on `path` with `object`: `sim`'s from the same
/// scene (pipeline::sessionSetup of cfg.scene) but for what the protocol
/// decides (the goal at the path's end, the corridor's true object radius,
/// the world's robot disc, eval's time limit and settle time, a 5 s wait for
/// the first fix, no state log).
pipeline::SessionSetup trialSessionSetup(const Path& path, const sim::ObjectSpec& object, const TrialConfig& cfg);

/// Runs one trial. Deterministic for a given spec (seed) and config.
TrialResult runTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg);

}  // namespace cp::eval
