#pragma once
// One push in simulation, lockstep (simulated time, seeded world and camera
// noise), with the scene's rendered cameras and the real perception in the
// loop, and a probe that measures the object's estimate error against the
// ground truth every tick: the tick's own estimate and, on the very same
// frames and odometry, those of shadow trackers (VisionTracker::addShadow).
// Shared by the onboard and the fused end-to-end tests.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_observer.hpp"
#include "pipeline/vision_tracker.hpp"

namespace cp::pipeline::testing {

/// Mean, RMS and worst of a stream of errors (m).
struct ErrorStats {
  double sum = 0, sum2 = 0, max = 0;
  int n = 0;
  void add(double e);
  double mean() const { return n ? sum / n : 1e9; }
  double rms() const;
};

/// Measures the object's estimate error, and what the robot was sent during
/// a blackout window of the onboard view.
struct PushProbe : SessionObserver {
  /// The tick's estimate, on every tick where it is valid.
  ErrorStats object_error;
  /// Shadow trackers (fed the same frames, VisionTracker::addShadow) and,
  /// on the ticks where the tick's estimate and every shadow's are valid,
  /// the errors of each: `common` (the tick's) and `shadow_error[i]`, so
  /// that they are compared on one set of instants.
  std::vector<const VisionTracker*> shadows;
  ErrorStats common;
  std::vector<ErrorStats> shadow_error;
  /// The robot's position estimate likewise: every valid tick, and on the
  /// ticks where the tick's and every shadow's robot estimate are valid.
  ErrorStats robot_error, common_robot;
  std::vector<ErrorStats> shadow_robot_error;

  double first_relocate = -1;
  double blackout_from = -1, blackout_for = 0;
  int blackout_ticks = 0, blackout_moving = 0;
  /// The object's true position when the view comes back and 5 s later.
  std::optional<Vec2> object_at_return, object_after_return;

  void onTick(const TickRecord& t) override;
};

struct VisionPushOptions {
  /// > 0: the onboard view is blanked this long from the first relocation on.
  double blackout_seconds = 0.0;
  /// Trackers fed the same frames and odometry as the loop's (measured by
  /// the probe, never driving the robot).
  std::vector<VisionTracker*> shadows;
  /// Polled every tick: true ends the push there (as the operator's Stop),
  /// once the test has measured what it asks.
  std::function<bool(const PushProbe&)> stop_when;
};

struct VisionPushOutcome {
  SessionResult result;
  PushProbe probe;
};

/// The push on `scene` with sensing: vision (every camera the scene has).
VisionPushOutcome runVisionPush(const Scene& scene, const VisionPushOptions& options = {});

/// "delivered (delivered) after 48.2 s simulated, final error 0.040 m,
/// corridor kept": how a push ended, for the tests' [measured] lines.
std::string describeEnd(const SessionResult& r);

/// `scene` with only its camera named `name` (by default its mount:
/// overhead, wall, onboard), for a shadow tracker of that camera alone. With
/// a camera that does not look down and `object.radius: auto`, the radius is
/// `onboard_radius` (only the overhead view shows the footprint).
Scene withOnlyCamera(const Scene& scene, const std::string& name, double onboard_radius);

/// `scene` with every camera but the one named `name`.
Scene withoutCamera(const Scene& scene, const std::string& name);

}  // namespace cp::pipeline::testing
