#pragma once
// The operator's web console (ui::ConsoleServer) as an observer of the
// push: it shows the plan, every tick and the camera overlay, the robot's
// link and bumper, the app's warnings (every spdlog warning or error while
// it runs: the corridor-width warning, link and odometry warnings), the
// summary at the end, and stays up for review --ui-linger seconds after
// the push ended (the robot already stopped). It takes the
// operator's Stop (the robot zeroed at once on the console's stop worker, as
// Ctrl-C does, and the loop stopping at its next tick), and
// with --hold a goal clicked on the map (refused when it lies in an
// obstacle or cannot be reached) and Start. Publishing copies under a short
// lock; serialising and JPEG encoding happen on the server's threads, so
// the console never delays a tick.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/occupancy_grid.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/safety_layer.hpp"
#include "ui/console_server.hpp"

namespace cp::pipeline {

struct ConsoleSetup {
  std::string address;  ///< "[HOST:]PORT"; empty: no console
  std::string token;    ///< required when HOST is not a loopback address
  bool hold = false;    ///< wait for Start (and take a goal) before planning
  /// s the console stays up after the push ended (--ui-linger); negative:
  /// the default, consoleLinger().
  double linger_s = -1.0;
};

/// The default of --ui-linger: 60 s when the operator can end it with Ctrl-C
/// at a terminal (`interactive`: stdin and stdout are one), else 0 (scripts
/// and tests, whose output goes to a file, are not held up). A value given
/// is kept.
double consoleLinger(const ConsoleSetup& setup, bool interactive);

/// Parses "[HOST:]PORT" into the server's options; InputError naming --ui.
ui::ConsoleOptions consoleOptions(const ConsoleSetup& setup);

class Console : public SessionObserver {
 public:
  /// Starts the server (prints "ui: URL"); `map` is shown and used to check
  /// goals, `planner_params` to check that a goal can be reached.
  Console(const ConsoleSetup& setup, const Scene& scene);
  /// A room's console (`corridor_push tidy`): `map` is the room's (a
  /// generated room has no map file), and the pushes are many: a push's end
  /// is not the console's (endRoom is), and showRoom lists the queue.
  Console(const ConsoleSetup& setup, const Scene& scene, const OccupancyGrid& map);
  ~Console() override;

  /// Takes the stop, hold and goal of the operator into `control`; the stop
  /// latches `safety` (zeros at once) before the session's next tick.
  void bind(SessionControl& control, robot_io::SafetyLayer& safety);
  /// Shows `driver`'s link state and bumper each tick; `kind` names it
  /// (robotino_rest, simulated). It must outlive the session's ticks.
  void watchRobot(robot_io::Driver& driver, const std::string& kind);

  void onPlan(const PlanInfo& plan) override;
  void onTick(const TickRecord& tick) override;
  bool wantsFrames() const override { return true; }
  void onFrame(const cv::Mat& overlay, const TickRecord& tick) override;
  void onEnd(const SessionResult& result) override;

  /// The room's objects, in queue order: shown in the Room panel and drawn
  /// on the map from now on (a room's console only).
  void showRoom(std::vector<ui::RoomObjectView> room);
  /// The end of a room's run: `summary` (its summary.json) as the end message.
  void endRoom(const nlohmann::json& summary);

  std::string url() const { return server_->url(); }
  /// A warning for the log panel (the log sink calls it; any thread).
  void log(const ui::LogLine& line) { server_->publishLog(line); }

 private:
  Console(const ConsoleSetup& setup, const Scene& scene, const OccupancyGrid& map, bool room_run);
  std::optional<std::string> checkGoal(double x, double y);

  ConsoleSetup setup_;
  OccupancyGrid map_;
  planning::PlannerParams planner_params_;
  double robot_radius_;
  double object_radius_guess_;
  std::unique_ptr<ui::ConsoleServer> server_;
  std::atomic<bool> stop_{false}, started_{false};
  robot_io::SafetyLayer* safety_ = nullptr;
  robot_io::Driver* driver_ = nullptr;
  std::string driver_kind_;
  mutable std::mutex mutex_;  // goal_, last object position
  std::optional<Vec2> goal_;
  std::optional<Vec2> object_;
  double object_radius_ = 0.0;
  double t0_ = -1.0;
  double push_t0_ = -1.0;  ///< the session's t of the first push tick
  cv::Mat frame_;          ///< the overlay with its legend
  bool room_run_ = false;  ///< a room's console: many pushes, one end
  std::vector<ui::RoomObjectView> room_;  ///< guarded by mutex_
  ui::SceneInfo last_scene_;              ///< the last plan's, guarded by mutex_
};

}  // namespace cp::pipeline
