#include "pipeline/push_run.hpp"

#include "core/errors.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

PushRun::PushRun(const RunOptions& opts, const Scene& scene, const std::filesystem::path& out_dir, double fps,
                 WhenBehind when_behind)
    : opts_(opts), outputs_(out_dir, scene.skill.v_max) {
  if (opts.overlay_video) video_ = std::make_unique<OverlayVideo>(out_dir, fps, when_behind);
  if (LiveWindow::available(opts.headless)) window_ = std::make_unique<LiveWindow>();
  if (!opts.console.address.empty()) console_ = std::make_unique<Console>(opts.console, scene);
}

void PushRun::attach(PushSession& session, robot_io::SafetyLayer& safety,
                     std::function<std::optional<std::string>()> fault) {
  session.addObserver(&outputs_);
  if (video_) session.addObserver(video_.get());
  if (window_) session.addObserver(window_.get());
  if (console_) session.addObserver(console_.get());
  for (SessionObserver* o : opts_.observers) session.addObserver(o);
  SessionControl control;
  LiveWindow* window = window_.get();
  control.stop_requested = [window] {
    return robot_io::StopGuard::stopRequested() || (window && window->stopRequested());
  };
  control.fault = std::move(fault);
  if (console_) console_->bind(control, safety);
  if (opts_.customise) opts_.customise(control);
  session.setControl(std::move(control));
}

std::string controllerName(const Scene& scene, const RunOptions& opts) {
  return opts.controller.empty() ? scene.skill.type : opts.controller;
}

int exitCodeOf(const SessionResult& r) {
  if (r.runtime_fault) return kExitRuntimeFault;
  return r.delivered ? kExitOk : kExitTaskFailed;
}

}  // namespace cp::pipeline
