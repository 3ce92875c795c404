#include "pipeline/unseen_object.hpp"

#include <fmt/format.h>

namespace cp::pipeline {

UnseenVerdict judgeUnseen(const UnseenObject& object, const Vec2& robot, double robot_radius,
                          const std::string& camera, double looked_s, double t) {
  UnseenVerdict v;
  v.apart = (object.last_seen - robot).norm();
  v.kept = v.apart < robot_radius + object.radius + kHiddenBesideRobot;
  if (v.kept)
    v.message = fmt::format("run: object '{}' unseen beside the robot ({:.2f} m apart): kept where it was last seen",
                            object.name, v.apart);
  else
    v.message = fmt::format("run: object '{}' (tag {}) not seen by the overhead camera ({}) for {:.1f} s at t={:.1f} s",
                            object.name, object.tag, camera, looked_s, t);
  return v;
}

}  // namespace cp::pipeline
