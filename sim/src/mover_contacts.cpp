#include "sim/mover_contacts.hpp"

#include <algorithm>

namespace cp::sim {

void MoverContactTally::update(const World& world) {
  const std::vector<MoverState> movers = world.movers();
  if (touching_.size() < movers.size()) touching_.resize(movers.size(), false);
  const Pose2 robot = world.robotPose();
  const Vec2 robot_v = robot.rotateToWorld(Vec2(world.robotVelocity().vx, world.robotVelocity().vy));
  const Vec2 object = world.objectCentre();
  const Twist2 ov = world.objectVelocityWorld();
  const Vec2 object_v(ov.vx, ov.vy);
  for (std::size_t i = 0; i < movers.size(); ++i) {
    const MoverState& m = movers[i];
    const Vec2 to_r = m.position - robot.position(), to_o = m.position - object;
    const double gap_r = to_r.norm() - robot_radius_ - m.radius;
    const double gap_o = to_o.norm() - object_radius_ - m.radius;
    min_gap_ = std::min({min_gap_, gap_r, gap_o});
    const bool contact = (gap_r < kContactTolerance && robot_v.dot(to_r) > 0.0) ||
                         (gap_o < kContactTolerance && object_v.dot(to_o) > 0.0);
    if (contact && !touching_[i]) ++contacts_;
    touching_[i] = contact;
  }
}

}  // namespace cp::sim
