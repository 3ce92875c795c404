#pragma once
// What every mode of a push shares around the session: the controller the
// scene (or --controller) names, the observers every push has (outputs,
// overlay video, live window) plus those the caller adds (the web console),
// the operator's stop, and the exit code.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/console.hpp"
#include "pipeline/overlay_video.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"

namespace cp::pipeline {

struct RunOptions {
  std::string controller;   ///< empty: the scene's controller.type (ours unless the scene says otherwise)
  bool headless = true;     ///< no live window
  bool overlay_video = true;  ///< write overlay.mp4
  ConsoleSetup console;     ///< the web console (--ui, --ui-token, --hold)
  /// More observers; they must outlive the run.
  std::vector<SessionObserver*> observers;
  /// Lets the caller add to the session's control (hold, goal, stop) after
  /// the mode has set its own; the mode's stop and fault checks stay.
  std::function<void(SessionControl&)> customise;
};

/// The observers and stop checks every push has, wired to one session.
class PushRun {
 public:
  /// Clear the output folder with clearPushOutputs() before anything is
  /// recorded into it; this only adds the observers.
  PushRun(const RunOptions& opts, const Scene& scene, const std::filesystem::path& out_dir, double fps,
          WhenBehind when_behind);
  /// Adds the observers and the control to `session` (`fault` may be empty).
  void attach(PushSession& session, robot_io::SafetyLayer& safety, std::function<std::optional<std::string>()> fault);
  /// The console (if any) shows `driver`'s link and bumper; `kind` names it.
  void watchRobot(robot_io::Driver& driver, const std::string& kind) {
    if (console_) console_->watchRobot(driver, kind);
  }
  const PushOutputs& outputs() const { return outputs_; }

 private:
  RunOptions opts_;
  PushOutputs outputs_;
  std::unique_ptr<OverlayVideo> video_;
  std::unique_ptr<LiveWindow> window_;
  std::unique_ptr<Console> console_;
};

/// The controller of this run: --controller, else the scene's.
std::string controllerName(const Scene& scene, const RunOptions& opts);

/// 0 delivered, 1 not delivered, 3 runtime fault (docs/cli.md).
int exitCodeOf(const SessionResult& r);

}  // namespace cp::pipeline
