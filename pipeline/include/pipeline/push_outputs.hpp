#pragma once
// The files a push leaves in its output folder (docs/formats.md): every
// tick to telemetry.csv as it happens, the plan to path.csv and
// corridor.json once known, and at the end one more telemetry row for the
// zero command the session's stop sent (a Stop can land between a tick's
// send and the next tick), summary.json (with the stage timings) and the
// figures. An observer of the session.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/telemetry.hpp"
#include "pipeline/session_observer.hpp"

namespace cp::pipeline {

/// Removes the files a push writes from `dir` (a reused --out).
void clearPushOutputs(const std::filesystem::path& dir);

class PushOutputs : public SessionObserver {
 public:
  /// `v_max` draws Eq. 7's speed limit in signals.png.
  PushOutputs(std::filesystem::path dir, double v_max);
  void onPlan(const PlanInfo& plan) override;
  void onTick(const TickRecord& tick) override;
  void onEnd(const SessionResult& result) override;

  const std::vector<TelemetryRow>& trace() const { return trace_; }

 private:
  std::filesystem::path dir_;
  double v_max_;
  TelemetryWriter telemetry_;
  std::vector<TelemetryRow> trace_;
  std::optional<TelemetryRow> last_row_;
  std::optional<PlanInfo> plan_;
};

/// summary.json's content (the console's end message shows the same).
nlohmann::json summaryJson(const SessionResult& r);

/// Writes summary.json atomically (core's writeFileAtomically: a temporary
/// file renamed over the old one). A failure is a RuntimeFault naming the file.
void writeSummaryJson(const SessionResult& r, const std::filesystem::path& file);

/// How the push ended, for the operator's log line: "final error 0.042 m"
/// after a push; for a session that ended before its push began, "no push
/// (ended after 12.3 s of waiting), the object 4.70 m from the goal" (or
/// "never seen").
std::string outcomeText(const SessionResult& r);

/// Collects the telemetry rows of the push ticks in memory (eval's figures, tests).
class TraceCollector : public SessionObserver {
 public:
  void onTick(const TickRecord& tick) override {
    if (tick.out) rows.push_back(tick.row);
  }
  std::vector<TelemetryRow> rows;
};

}  // namespace cp::pipeline
