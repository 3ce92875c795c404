#include "pipeline/room_range_filter.hpp"

#include <cmath>

namespace cp::pipeline {

RoomRangeFilter::RoomRangeFilter(StateSource& inner, std::function<std::vector<MovingObstacle>()> others,
                                 double robot_radius, double tolerance)
    : inner_(inner), others_(std::move(others)), robot_radius_(robot_radius), tolerance_(tolerance) {}

bool RoomRangeFilter::next(TickState& out) {
  if (!inner_.next(out)) return false;
  std::vector<RangeReading>& ranges = out.movers.ranges;
  if (ranges.empty()) return true;
  const std::vector<MovingObstacle> discs = others_();
  if (discs.empty()) return true;
  // The sensors sit on the robot's rim: a reading ends r + d from its centre.
  const Pose2 robot = out.true_robot ? *out.true_robot : out.robot;
  const double rim = robot_radius_;
  for (RangeReading& r : ranges) {
    if (r.distance >= r.max_range) continue;
    const double a = robot.yaw + r.bearing;
    const Vec2 end = robot.position() + (rim + r.distance) * Vec2(std::cos(a), std::sin(a));
    for (const MovingObstacle& d : discs)
      if ((end - d.position).norm() <= d.radius + tolerance_) {
        r.distance = r.max_range;
        ++dropped_;
        break;
      }
  }
  return true;
}

}  // namespace cp::pipeline
