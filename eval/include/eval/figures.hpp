#pragma once
// The figures of an evaluation, from its runs (drawn by plots): the paper's
// Fig. 6 (a sine trial), Fig. 7 right (activation over time), Fig. 8 (wide
// and narrow corridor), Fig. 9 (with and without compensation), one example
// trajectory per width and path, and a Table I bar chart per controller.
#include <filesystem>
#include <string>
#include <vector>

#include "eval/protocol.hpp"
#include "eval/tally.hpp"
#include "eval/trial_runner.hpp"
#include "plots/efficiency_chart.hpp"
#include "plots/success_rate_chart.hpp"
#include "sim/object_set.hpp"

namespace cp::eval {

/// The Table I cells of one controller (every path and width it ran), with
/// the paper's rates where it gives them.
plots::SuccessTable successTable(const EvalTally& tally, const std::string& controller);
plots::SuccessTable successTable(const std::vector<TrialResult>& results, const std::string& controller);
/// The efficiency of every (controller, path, width) cell, in the order the
/// results first name them: cellEfficiency's medians over the delivered trials.
plots::EfficiencyTable efficiencyTable(const EvalTally& tally, double v_max);
plots::EfficiencyTable efficiencyTable(const std::vector<TrialResult>& results, double v_max);
/// Writes into `out` (each as .png and .svg):
///  - table1_<controller>: success rate per path and width, per controller;
///  - efficiency: median time / (path length / V_max) and robot path / object
///    path per cell, one bar per controller;
///  - trace_<controller>_<path>_w<width>.csv: the telemetry of each example trial below;
///  - trajectories_<path>: the first controller's trial 0 of the first object, one panel per width;
///  - fig6_sine: that sine trial at w = 1.6 m (or the width nearest to it);
///  - fig8_corridor_widths: the same on the widest and the narrowest sine corridor;
///  - activation (Fig. 7, right) and compensation (Fig. 9, the trial re-run
///    with no_compensation) of the Fig. 6 trial.
///  - learned_response of the Fig. 6 trial when its object is anisotropic
///    and the controller learns its response: the rolling axis learned
///    against the simulator's true one, over time.
/// The example trials are re-run with their trace (deterministic per spec).
/// The tables come from the tally, the examples from the plan (only the
/// plan's own trials: a shard draws the examples it ran).
void writeEvalFigures(const TrialPlan& plan, const EvalTally& tally, const std::vector<sim::ObjectSpec>& objects,
                      const TrialConfig& cfg, const std::filesystem::path& out);
/// The same for a sweep held in vectors (small sweeps and tests).
void writeEvalFigures(const std::vector<TrialSpec>& specs, const std::vector<TrialResult>& results,
                      const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg,
                      const std::filesystem::path& out);

}  // namespace cp::eval
