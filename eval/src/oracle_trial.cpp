#include "eval/oracle_trial.hpp"

#include "eval/oracle_controller.hpp"

namespace cp::eval {

namespace {

/// 3 success, 2 delivered with the robot's disc alone past the edge, 1 delivered, 0 not.
int outcomeClass(const TrialResult& r) {
  if (r.success()) return 3;
  if (r.delivered) return r.object_violated ? 1 : 2;
  return 0;
}

}  // namespace

bool betterOutcome(const TrialResult& a, const TrialResult& b) {
  const int ca = outcomeClass(a), cb = outcomeClass(b);
  if (ca != cb) return ca > cb;
  if (ca == 3) return a.time_s < b.time_s;
  if (ca > 0) return a.max_violation_m < b.max_violation_m;
  return a.final_error_m < b.final_error_m;
}

OracleSearch searchOracleTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg,
                               bool try_all, const std::vector<OraclePolicy>& policies) {
  OracleSearch search;
  bool have = false;
  for (const OraclePolicy& p : policies) {
    TrialSpec s = spec;
    s.controller = kOraclePolicyPrefix + p.name;
    TrialConfig c = cfg;
    if (p.perfect_sensing) c.sensing = "perfect";
    TrialResult r = runTrial(s, object, c);
    if (!have || betterOutcome(r, search.best)) {
      search.best = r;
      search.policy = p.name;
      have = true;
    }
    search.tried.emplace_back(p.name, std::move(r));
    if (search.best.success() && !try_all) break;
  }
  search.best.spec = spec;
  search.best.spec.controller = kOracleName;
  search.best.reason += " [oracle: " + search.policy + "]";
  return search;
}

TrialResult runOracleTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg) {
  return searchOracleTrial(spec, object, cfg).best;
}

}  // namespace cp::eval
