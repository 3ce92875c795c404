#include "eval/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "core/corridor.hpp"
#include "core/telemetry.hpp"
#include "eval/protocol.hpp"
#include "eval/report.hpp"
#include "plots/activation_figure.hpp"
#include "plots/compensation_figure.hpp"
#include "plots/learned_response_figure.hpp"
#include "plots/signals_figure.hpp"
#include "plots/trajectory_figure.hpp"
#include "sim/object_class.hpp"

namespace cp::eval {

namespace {

bool sameWidth(double a, double b) { return std::abs(a - b) < 1e-6; }

/// Re-runs one trial with its trace, for the figures.
TrialResult traced(TrialSpec spec, const std::string& controller, const sim::ObjectSpec& object, TrialConfig cfg) {
  spec.controller = controller;
  cfg.record_trace = true;
  return runTrial(spec, object, cfg);
}

std::string outcome(const TrialResult& r) {
  return r.success() ? "success" : (r.delivered ? "delivered, corridor violated" : "not delivered");
}

struct Example {
  TrialSpec spec;
  TrialResult result;
  Corridor corridor;
};

/// Trials of the example's cell (controller, path, width) in the sweep.
std::uint64_t cellTrials(const EvalTally& tally, const TrialSpec& spec) {
  for (const TallyCell& t : tally.cells())
    if (t.controller == spec.controller && t.path == spec.path && sameWidth(t.width, spec.width)) return t.trials;
  return 0;
}

plots::TrajectoryPanel panelOf(const Example& e, const EvalTally& tally) {
  const std::uint64_t cell_trials = cellTrials(tally, e.spec);
  char title[200];
  // zeta as the paper gives it for narrow corridors (Fig. 8); which trial of
  // its cell the panel draws.
  std::snprintf(title, sizeof title, "%s, %s, w = %.1f m, #gz = %.2f, one of %llu trials: %s",
                e.spec.controller.c_str(), e.spec.object.c_str(), e.spec.width, e.corridor.zeta(),
                static_cast<unsigned long long>(cell_trials), outcome(e.result).c_str());
  plots::TrajectoryPanel p;
  p.title = title;
  p.corridor = e.corridor;
  p.trace = e.result.trace;
  p.goal = e.corridor.path().back();
  return p;
}

}  // namespace

plots::SuccessTable successTable(const EvalTally& tally, const std::string& controller) {
  plots::SuccessTable table;
  table.controller = controller;
  for (const TallyCell& t : tally.cells()) {
    if (t.controller != controller) continue;
    auto it = std::find_if(table.cells.begin(), table.cells.end(), [&](const plots::SuccessCell& c) {
      return c.path == t.path && sameWidth(c.width, t.width);
    });
    if (it == table.cells.end()) {
      plots::SuccessCell c;
      c.path = t.path;
      c.width = t.width;
      const double paper = paperTableI(t.path, t.width);
      c.reference_percent = paper >= 0 ? paper : kNaN;
      table.cells.push_back(c);
      it = table.cells.end() - 1;
    }
    it->trials += static_cast<int>(t.trials);
    it->successes += static_cast<int>(t.success);
  }
  return table;
}

plots::SuccessTable successTable(const std::vector<TrialResult>& results, const std::string& controller) {
  return successTable(tallyOf(results), controller);
}

plots::EfficiencyTable efficiencyTable(const EvalTally& tally, double v_max) {
  plots::EfficiencyTable table;
  char title[120];
  std::snprintf(title, sizeof title, "efficiency of the delivered trials (medians, V#dmax#u = %.2f m/s)", v_max);
  table.title = title;
  for (const TallyCell& t : tally.cells()) {
    const CellEfficiency e = cellEfficiency(t, protocolPath(t.path).length(), v_max);
    plots::EfficiencyCell c;
    c.controller = t.controller;
    c.path = t.path;
    c.width = std::round(t.width * 1000.0) / 1000.0;
    c.delivered = e.delivered;
    c.time_ratio = e.time_ratio;
    c.path_ratio = e.path_ratio;
    // A delivered trial whose object never moved has no path ratio: no bar.
    if (!std::isfinite(c.path_ratio)) c.delivered = 0;
    table.cells.push_back(c);
  }
  return table;
}

plots::EfficiencyTable efficiencyTable(const std::vector<TrialResult>& results, double v_max) {
  return efficiencyTable(tallyOf(results), v_max);
}

namespace {

/// The tables of the tally, then the example trials re-run with their trace.
void writeFigures(const std::vector<TrialSpec>& example_specs, const EvalTally& tally,
                  const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg,
                  const std::filesystem::path& out) {
  for (const std::string& c : tally.controllers())
    plots::writeSuccessRateChart(out / ("table1_" + c), successTable(tally, c));
  plots::writeEfficiencyChart(out / "efficiency", efficiencyTable(tally, cfg.scene.skill.v_max));

  std::map<std::string, std::vector<Example>> per_path;
  for (const TrialSpec& s : example_specs) {
    const sim::ObjectSpec& object = sim::findObject(objects, s.object);
    Example e{s, traced(s, s.controller, object, cfg),
              Corridor(protocolPath(s.path), s.width, cfg.world.robot_radius, object.bounding_radius)};
    // The example's telemetry beside its figures: alpha, gamma, psi_push,
    // targets per tick, to trace where a trial leaves the corridor.
    char name[96];
    std::snprintf(name, sizeof name, "trace_%s_%s_w%.2f.csv", s.controller.c_str(), s.path.c_str(), s.width);
    TelemetryWriter csv(out / name);
    for (const TelemetryRow& row : e.result.trace) csv.write(row);
    per_path[s.path].push_back(std::move(e));
  }
  for (auto& [path, examples] : per_path) {
    std::sort(examples.begin(), examples.end(),
              [](const Example& a, const Example& b) { return a.spec.width > b.spec.width; });
    std::vector<plots::TrajectoryPanel> panels;
    std::uint64_t most = 0;
    for (const Example& e : examples) {
      most = std::max(most, cellTrials(tally, e.spec));
      panels.push_back(panelOf(e, tally));
    }
    const std::string sample = path + " path: one example trial per cell (of up to " + std::to_string(most) +
                               " trials per cell; every trial is in trials.csv)";
    plots::writeTrajectoryPanels(out / ("trajectories_" + path), panels, 2, sample);
  }

  const auto sine = per_path.find("sine");
  if (sine == per_path.end() || sine->second.empty()) return;
  const std::vector<Example>& examples = sine->second;  // wide to narrow
  // Fig. 6: the paper's sine trial had w = 1.6 m.
  const Example& fig6 = *std::min_element(examples.begin(), examples.end(), [](const Example& a, const Example& b) {
    return std::abs(a.spec.width - 1.6) < std::abs(b.spec.width - 1.6);
  });
  plots::writeTrajectoryPanels(out / "fig6_sine", {panelOf(fig6, tally)});
  if (examples.size() >= 2)
    plots::writeTrajectoryPanels(out / "fig8_corridor_widths", {panelOf(examples.front(), tally), panelOf(examples.back(), tally)});
  plots::writeActivationFigure(out / "activation", fig6.result.trace);
  plots::SignalsOptions signals;
  char title[160];
  std::snprintf(title, sizeof title, "%s, sine, w = %.1f m", fig6.spec.controller.c_str(), fig6.spec.width);
  signals.title = title;
  signals.v_max = cfg.scene.skill.v_max;
  plots::writeSignalsFigure(out / "signals", fig6.result.trace, signals);
  // What the skill learned of an anisotropic object, against the simulator's
  // true axis (only a skill that learns writes the learned_* columns).
  const sim::ObjectSpec& fig6_object = sim::findObject(objects, fig6.spec.object);
  const bool learned = std::any_of(fig6.result.trace.begin(), fig6.result.trace.end(),
                                   [](const TelemetryRow& r) { return std::isfinite(r.learned_axis); });
  if (sim::isAnisotropic(fig6_object) && learned) {
    plots::LearnedResponseOptions learned_options;
    std::snprintf(title, sizeof title, "%s, sine, w = %.1f m: what it learned of %s", fig6.spec.controller.c_str(),
                  fig6.spec.width, fig6_object.name.c_str());
    learned_options.title = title;
    learned_options.true_axis_body = fig6_object.friction.easy_axis_yaw;
    plots::writeLearnedResponseFigure(out / "learned_response", fig6.result.trace, learned_options);
  }
  // Fig. 9: the paper's controller on the same trial with and without its
  // compensation term (Eq. 6) and nothing else changed (Eq. 7 stays on in
  // both; `no_compensation` would also drop it). Eq. 6 is forced on in the
  // first run so a scene's `compensation: false` cannot make both lack it.
  TrialConfig with_cfg = cfg, without_cfg = cfg;
  with_cfg.scene.skill.compensation = true;
  without_cfg.scene.skill.compensation = false;
  const TrialResult with = traced(fig6.spec, "paper", fig6_object, with_cfg);
  const TrialResult without = traced(fig6.spec, "paper", fig6_object, without_cfg);
  plots::writeCompensationFigure(out / "compensation", fig6.corridor, with.trace, without.trace, cfg.scene.skill.v_max);
}

std::size_t indexOf(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

void writeEvalFigures(const TrialPlan& plan, const EvalTally& tally, const std::vector<sim::ObjectSpec>& objects,
                      const TrialConfig& cfg, const std::filesystem::path& out) {
  // One example per (path, width): the first controller's trial 0 of the
  // first object, where this shard holds it.
  std::vector<TrialSpec> examples;
  if (plan.size() > 0) {
    const TrialSpec first = plan.at(0);
    const ProtocolOptions& o = plan.options();
    const std::size_t c = indexOf(o.controllers, first.controller), ob = indexOf(plan.objects(), first.object);
    for (std::size_t p = 0; p < o.paths.size(); ++p)
      for (std::size_t w = 0; w < o.widths.size(); ++w)
        if (auto s = plan.find(c, p, w, ob, 0)) examples.push_back(*s);
  }
  writeFigures(examples, tally, objects, cfg, out);
}

void writeEvalFigures(const std::vector<TrialSpec>& specs, const std::vector<TrialResult>& results,
                      const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg,
                      const std::filesystem::path& out) {
  std::vector<TrialSpec> examples;
  for (const TrialSpec& s : specs)
    if (s.controller == specs.front().controller && s.trial == 0 && s.object == specs.front().object)
      examples.push_back(s);
  writeFigures(examples, tallyOf(results), objects, cfg, out);
}

}  // namespace cp::eval
