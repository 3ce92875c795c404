#pragma once
// What the operator's console shows, as plain values the control loop hands
// over (ConsoleServer::setScene / publishTick). Unknown numbers are NaN and
// reach the page as JSON null.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/geometry.hpp"

namespace cp::ui {

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

/// One object of a room being tidied (`corridor_push tidy`), as the queue
/// panel lists it and the map draws it (delivered ones greyed).
struct RoomObjectView {
  std::string name;
  std::string status;  ///< waiting | pushing | delivered | skipped | not delivered
  Vec2 position{0.0, 0.0};  ///< where it was last seen
  double radius = 0.1;
  int order = -1;      ///< 1-based delivery order once delivered, else -1
  std::string reason;  ///< why it was skipped or not delivered
};

/// The plan: drawn once per (re)plan, under the live layer.
struct SceneInfo {
  /// The occupancy map as an image (CV_8UC1 or CV_8UC3, row 0 at the top, as
  /// a ROS map_server PGM): it is shown as is, dark = occupied.
  cv::Mat map;
  Vec2 map_origin{0.0, 0.0};  ///< world position of the image's lower-left corner
  double map_resolution = 0.05;  ///< metres per pixel
  std::vector<Vec2> path;        ///< planned path, world frame
  /// Corridor width per path point, or one value for the whole corridor;
  /// empty: no corridor drawn.
  std::vector<double> corridor_widths;
  std::optional<Vec2> goal;
  double robot_radius = 0.23;
  double object_radius = kUnknown;  ///< until estimated
  /// A tidy run's room, in its queue order (the one pushed now first, then
  /// those still to come, then the delivered and given up); empty: one push.
  std::vector<RoomObjectView> room;
};

/// Per-stage latency of one tick, milliseconds.
struct StageTimings {
  double detect = kUnknown;
  double estimate = kUnknown;
  double skill = kUnknown;
  double send = kUnknown;
};

/// The link to the robot as the driver sees it (robot_io::ConnectionState).
struct RobotLink {
  std::string driver;  ///< what drives: robotino_rest, simulated, ...
  std::string state;   ///< connected, connecting, degraded, failed, disconnected
  std::string error;   ///< the driver's latest error, empty since the last success
  std::optional<bool> bumper;      ///< pressed; nullopt when not reported
  double battery_v = kUnknown;     ///< V; unknown where the driver does not report it
  bool battery_low = false;        ///< the robot says so
};

/// A person or other untagged mover as the loop knows it (world frame).
struct MoverView {
  Vec2 position{0.0, 0.0};
  Vec2 velocity{0.0, 0.0};  ///< m/s
  double radius = 0.25;     ///< m
};

/// The collision monitor's zones on one tick, as it swept them: the robot's
/// disc (and the object's, when swept) along `direction` over the stop
/// zone, then over the slowdown zone beyond it.
struct MonitorZone {
  Vec2 direction{0.0, 0.0};  ///< world, unit
  double stop_m = 0.0;
  double slowdown_m = 0.0;
  bool object = false;       ///< the object's disc is swept too
};

/// One control tick, as the page plots and draws it.
struct TickInfo {
  double t = 0.0;       ///< seconds since the session started
  /// Seconds since the push began (the plan made, the hold released): the
  /// clock of summary.json's time_s and of the signal plots; unknown while
  /// the session still waits (holding, robot or object not yet seen).
  double push_t = kUnknown;
  std::string state;    ///< approach, push, relocate, done, failed, stopped, waiting, ...
  std::string reason;   ///< why the state is what it is (free text for the operator)
  Pose2 robot;
  bool robot_ok = false;
  Vec2 object{kUnknown, kUnknown};
  double object_radius = kUnknown;
  bool object_ok = false;
  std::optional<Vec2> target;  ///< the skill's target point
  Twist2 command;              ///< what was sent, robot frame
  double speed = kUnknown;     ///< |v| of the command, m/s
  double gamma = kUnknown;
  double mu_gamma = kUnknown;
  double psi_push = kUnknown;
  double alpha = kUnknown;
  double mu_alpha = kUnknown;
  double sigma_alpha = kUnknown;
  StageTimings timings;
  std::optional<RobotLink> link;  ///< nullopt where no robot is driven (replay)
  std::vector<MoverView> movers;  ///< people and other movers in the tick's state
  /// The collision monitor's verdict (clear | slowdown | stop; empty where it
  /// does not run) and its speed scale.
  std::string monitor;
  double monitor_scale = kUnknown;
  std::optional<MonitorZone> zone;  ///< nullopt while the robot does not translate or no monitor runs
};

/// A warning or error of the app's log, for the console's log panel.
struct LogLine {
  std::string level;  ///< warning | error | critical
  std::string text;
  double t = kUnknown;  ///< the session's t of the latest tick when it was logged
};

}  // namespace cp::ui
