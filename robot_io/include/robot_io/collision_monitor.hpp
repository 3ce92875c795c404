#pragma once
// The collision monitor: a safety function of its own, beside the safety
// layer, that keeps people and other untagged movers out of the push. Like
// nav2's collision monitor it checks every tick, independently of the
// planner and the skill, a stop zone and a slowdown zone:
//  - the robot's and the object's swept area over the next `horizon`
//    seconds at the commanded velocity, against each mover predicted forward
//    at its own velocity (when do the two discs meet, and how far has the
//    robot travelled by then);
//  - the corridor ahead of the object (where the push will take it);
//  - the distance sensors in the direction of motion (what the overhead
//    camera cannot see under its blind spots).
// The stop zone is the stopping distance at the current speed (v^2 / 2a with
// the safety layer's deceleration), plus the distance covered over the
// sensing latency, plus a margin; over the slowdown zone beyond it the speed
// is scaled down linearly. Each piece is a pure function, tested alone, and
// checkCollision() combines them in one place. Depends on core only.
#include <limits>
#include <optional>
#include <string>

#include "core/corridor.hpp"
#include "core/geometry.hpp"
#include "core/moving_obstacles.hpp"

namespace cp::robot_io {

/// The monitor's parameters (scene.yaml `collision_monitor:`); each is
/// declared once with its range in collision_monitor_params.cpp.
struct CollisionMonitorParams {
  bool enabled = true;
  double horizon = 2.0;             ///< s, how far ahead the swept areas and the movers are predicted
  double latency = 0.15;            ///< s, from a mover's exposure to the command reaching the robot
  double stop_margin = 0.3;         ///< m, kept between a mover and the robot or object at rest (room to replan round it)
  double slowdown_distance = 0.5;   ///< m of travel beyond the stop zone over which speed drops to 0
  double min_scale = 0.2;           ///< a slowdown below this scale is a stop (no endless creeping up to a person)
  double corridor_ahead = 1.5;      ///< m of corridor ahead of the object that must be clear
  double range_stop_distance = 0.08;  ///< m, a distance reading below this in the direction of motion stops
  double range_cone = 1.0471975511965976;  ///< rad, half-angle of "the direction of motion" (pi/3)
  double range_timeout = 0.5;       ///< s, older distance readings are ignored
  double object_tolerance = 0.15;   ///< m, a reading ending this close to the object's disc is the object (its estimate drifts while a camera on the robot does not see it)
  double mover_timeout = 0.5;       ///< s, a mover this fresh is predicted at its velocity
  double mover_hold = 2.0;          ///< s more it is kept standing at its last position, then dropped
  double stuck_timeout = 8.0;       ///< s stopped for a mover before the push replans around it
  double replan_inflation = 0.3;    ///< m added to a mover's radius when it becomes a map obstacle
  /// m/s^2, the deceleration the stopping distance assumes: the safety
  /// layer's max_linear_accel (not a key of its own; loadScene copies it).
  double deceleration = 0.8;
};

enum class MonitorVerdict { Clear, Slowdown, Stop };
/// "clear" | "slowdown" | "stop" (telemetry.csv's monitor column).
const char* toString(MonitorVerdict v);

/// What the monitor looks at on one tick. World frame except `cmd`.
struct MonitorInput {
  double now = 0.0;                 ///< s, the loop's clock (the movers' stamps are on it)
  Pose2 robot;
  double robot_radius = 0.23;
  Twist2 cmd;                       ///< the skill's command, robot frame
  double current_speed = 0.0;       ///< m/s, the robot's speed now (the last command sent)
  bool object_known = false;
  Vec2 object = Vec2::Zero();
  double object_radius = 0.0;
  const Corridor* corridor = nullptr;  ///< null while there is no plan
  const MoverPicture* movers = nullptr;
};

struct MonitorResult {
  MonitorVerdict verdict = MonitorVerdict::Clear;
  double scale = 1.0;               ///< in [0, 1], applied to the whole command
  int mover_id = -1;                ///< the mover that decided it (-1: none or a distance sensor)
  /// m, the smallest gap now between any mover and the robot or the object
  /// (infinite without movers).
  double clearance = std::numeric_limits<double>::infinity();
  /// m the robot may still travel before the deciding contact (infinite: none).
  double travel = std::numeric_limits<double>::infinity();
  double stop_distance = 0.0;       ///< m, the stop zone this tick
  /// The zones as the monitor swept them this tick, for drawing: the
  /// commanded direction of travel (world, unit; zero while the robot does
  /// not translate), the slowdown zone's length beyond the stop zone, and
  /// whether the object was swept with the robot (it is driven towards).
  Vec2 direction = Vec2::Zero();
  double slowdown_distance = 0.0;
  bool object_swept = false;
  std::string reason;               ///< empty when clear
};

/// The stop zone: v^2 / (2 deceleration) + v * latency + stop_margin.
double stopDistance(double speed, const CollisionMonitorParams& p);

/// Speed scale for `travel` metres left before contact: 0 within the stop
/// zone, rising linearly to 1 at stop_distance + slowdown_distance.
double slowdownScale(double travel, double stop_distance, double slowdown_distance);

/// Where a mover is believed to be at `now`: predicted along its velocity
/// while its measurement is at most mover_timeout old, kept standing at its
/// last measured position for mover_hold more (it may still be there), then
/// gone (nullopt). A mover never measured (stamp < 0) is gone.
std::optional<MovingObstacle> moverAt(const MovingObstacle& m, double now, const CollisionMonitorParams& p);

/// The distance a disc at `p` of `radius` moving at `velocity` travels
/// before a mover (predicted at its own velocity) comes within `margin` of
/// it, looking `horizon` seconds ahead; infinite when they do not meet in
/// that time or the disc moves away from an overlapping mover, 0 when they
/// are within the margin already and the disc moves towards it.
double travelToContact(const Vec2& p, double radius, const Vec2& velocity, const MovingObstacle& m,
                       double margin, double horizon);

/// The arc length along the corridor from the object's front to the first
/// place (within `ahead` metres of the object's projection) where the
/// mover, predicted over `horizon` seconds, lies inside the corridor; less
/// `margin`; infinite when it stays out of that stretch.
double corridorTravelToMover(const Corridor& corridor, const Vec2& object, double object_radius,
                             const MovingObstacle& m, double ahead, double horizon, double margin);

/// How far a disc of `radius` at the origin moving along `velocity` travels
/// before its front reaches `point` (the same frame); infinite when the
/// point is behind, beside the swept band, or farther than `max_travel`.
double sweptTravelToPoint(const Vec2& point, const Vec2& velocity, double radius, double max_travel);

/// A distance reading closer than range_stop_distance, within range_cone
/// of the direction of motion, whose point the robot's swept disc reaches
/// within range_stop_distance of travel, and that is not the object
/// itself: its bearing (robot frame) and distance. nullopt when none, when
/// the robot is not translating, or when the readings are older than
/// range_timeout. (Any reading in the cone used to stop: a wall passed
/// parallel 3-4 cm off held pushes along walls until their timeout.)
struct RangeHit {
  double bearing = 0.0;
  double distance = 0.0;
};
std::optional<RangeHit> rangeStop(const MonitorInput& in, const CollisionMonitorParams& p);

/// The monitor: every zone, every mover, the distance sensors; the
/// smallest scale wins. A disabled monitor returns Clear with scale 1.
MonitorResult checkCollision(const MonitorInput& in, const CollisionMonitorParams& p);

/// The command scaled by `r.scale` (zero on Stop); the heading rate is kept
/// only while translation is allowed at all.
Twist2 applyMonitor(const Twist2& cmd, const MonitorResult& r);

}  // namespace cp::robot_io
