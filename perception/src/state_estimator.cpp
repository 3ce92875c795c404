#include "perception/state_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/angles.hpp"
#include "perception/robot_silhouette.hpp"

namespace cp::perception {

StateEstimator::StateEstimator(const StateEstimatorParams& params)
    : p_(params), robot_(params.robot), object_(params.object), radius_(params.configured_object_radius) {
  std::ostringstream os;
  os << "configured radius " << radius_ << " m";
  radius_note_ = os.str();
}

void StateEstimator::addObservation(const OverheadObservation& obs) {
  if (obs.robot_seen) robot_.addFix(obs.stamp, obs.robot);
  if (obs.object_seen) {
    const cp::Vec2 centre = have_footprint_
                                ? footprint_.centreFromTag(obs.object_tag.tag_centre, obs.object_tag.tag_yaw)
                                : obs.object_tag.tag_centre;
    if (addObjectFix(obs.stamp, centre) != FixResult::RejectedOutlier) {
      tag_offset_ = obs.object_tag.tag_centre - centre;
      noteObjectYaw(obs.stamp, obs.object_yaw);
    }
  }
}

FixResult StateEstimator::addObjectFix(double stamp, const cp::Vec2& centre, double sigma) {
  const FixResult r = object_.addFix(stamp, centre, sigma);
  if (r == FixResult::Accepted || r == FixResult::Initialised || r == FixResult::Reinitialised) noteObjectFix(stamp);
  return r;
}

void StateEstimator::noteObjectYaw(double stamp, double yaw) {
  // Frames may arrive out of order (two cameras, each with its latency).
  if (std::isfinite(yaw_) && stamp < yaw_stamp_) return;
  yaw_ = cp::wrapAngle(yaw);
  yaw_stamp_ = stamp;
}

void StateEstimator::noteObjectFix(double stamp) {
  if (p_.contact_prediction_after <= 0.0) return;
  const RobotEstimate r = robot_.estimateAt(stamp);
  const ObjectEstimate o = object_.estimate(stamp);
  if (!r.valid || !o.valid) return;
  contact_distance_ = std::min((o.position - r.pose.position()).norm(), p_.robot_radius + radius_);
  const cp::Vec2 bearing = r.pose.rotateToLocal(o.position - r.pose.position());
  if (bearing.norm() > 1e-9) contact_bearing_ = bearing.normalized();
  swept_ = o.position;
}

void StateEstimator::addOdometry(double stamp, const cp::Pose2& odom) {
  robot_.addOdometry(stamp, odom);
  if (contact_distance_ <= 0.0) return;
  // Step by step (each odometry sample moves the robot a few mm), so a
  // robot that drives on pushes the object however far it goes; computed
  // from the last fix alone, a robot more than twice the contact distance
  // past it would find it behind again (a 0.6 m jump back to the last fix,
  // overhead, straight path, the tin hidden behind the robot).
  const RobotEstimate r = robot_.estimate(stamp);
  if (r.valid) swept_ = pushedByRobot(swept_, r.pose);
}

cp::Vec2 StateEstimator::pushedByRobot(const cp::Vec2& object, const cp::Pose2& robot) const {
  const cp::Vec2 d = object - robot.position();
  const double n = d.norm();
  if (n >= contact_distance_) return object;
  // A robot that came past the object (a late fix, a jump of its pose)
  // pushes it ahead of it, along the bearing it was last seen at, not behind.
  const cp::Vec2 ahead = robot.rotateToWorld(contact_bearing_);
  const cp::Vec2 u = n > 1e-9 && d.dot(ahead) > 0.0 ? cp::Vec2(d / n) : ahead;
  return robot.position() + contact_distance_ * u;
}

void StateEstimator::addObservation(const OnboardObservation& obs) {
  const auto grow = [](double base, double range) { return base * (1.0 + range * range); };
  if (obs.robot_in_world_seen)
    robot_.addFix(obs.stamp, obs.robot_in_world, grow(p_.onboard.robot_position_sigma, obs.anchor_range),
                  grow(p_.onboard.robot_yaw_sigma, obs.anchor_range));
  if (!obs.object_seen) return;
  // The robot's pose at the frame's own stamp (odometry between fixes), so
  // a late frame places the object where the robot was when it was taken.
  const RobotEstimate r = robot_.estimateAt(obs.stamp);
  if (!r.valid) return;
  if (addObjectFix(obs.stamp, r.pose.transformToWorld(obs.object.position()),
                   grow(p_.onboard.object_sigma, obs.object_range)) != FixResult::RejectedOutlier)
    noteObjectYaw(obs.stamp, r.pose.yaw + obs.object.yaw);
}

void StateEstimator::setOverheadView(const Eigen::Vector3d& camera, double robot_height, const TagMount& object_tag) {
  // The tag's black square at any yaw (its corners' circle): libapriltag
  // loses the tag as soon as the robot's silhouette reaches the square (it
  // merges with the robot's dark top); on eval's straight path this
  // predicts the loss of the tin's tag within 1 cm of where it happens.
  overhead_ = OverheadView{camera, robot_height, object_tag.height, 0.5 * std::sqrt(2.0) * object_tag.size};
}

void StateEstimator::setFootprint(const ObjectFootprint& f) {
  std::ostringstream os;
  if (f.trustworthy) {
    footprint_ = f;
    have_footprint_ = true;
    radius_ = f.radius;
    os << "from the image: " << f.radius << " m (" << f.reason << ")";
  } else if (have_footprint_) {
    os << "from an earlier image: " << radius_ << " m; latest estimate not trusted (" << f.reason << ")";
  } else {
    os << "configured radius " << p_.configured_object_radius << " m: image estimate not trusted (" << f.reason
       << ")";
    radius_ = p_.configured_object_radius;
  }
  radius_note_ = os.str();
}

PerceptionState StateEstimator::state(double now) const {
  PerceptionState s;
  s.now = now;
  s.robot = robot_.estimate(now);
  s.object = object_.estimate(now);
  // Out of view for a while: the object cannot be where the robot now is;
  // a robot that drove on towards it has pushed it (contact geometry).
  const cp::Vec2 tracked = s.object.position;  // the last fix (extrapolated a little): the object left where it was
  if (s.object.valid && s.robot.valid && contact_distance_ > 0.0 && s.object.age > p_.contact_prediction_after) {
    // The swept position once the robot has come past the last fix along
    // the bearing it was seen at (then it has pushed it that far), and
    // always with an overhead camera (it sees the object again as soon as
    // the robot leaves it). From the last fix while an onboard camera's
    // robot is short of it: relocating round the object, a robot grazing
    // its bounding circle leaves it where it was, and a swept estimate
    // would turn the camera away from it for good.
    const cp::Vec2 ahead = s.robot.pose.rotateToWorld(contact_bearing_);
    const bool passed = (tracked - s.robot.pose.position()).dot(ahead) <= 0.0;
    s.object.position = pushedByRobot(passed || overhead_ ? swept_ : tracked, s.robot.pose);
  }
  if (overhead_ && s.object.valid && s.robot.valid) {
    // Hidden where the prediction puts it or where it was last seen: the
    // truth lies between (a robot approaching it pushes it later than the
    // prediction, which only knows the distance at the last fix), and a
    // prediction a few cm off must not call a hidden tag missing.
    const RobotSilhouette robot{true, s.robot.pose.position(), p_.robot_radius, overhead_->robot_height};
    const auto hidden = [&](const cp::Vec2& at) {
      return robotHidesDisc(robot, overhead_->camera, overhead_->tag_height, at + tag_offset_, overhead_->tag_reach);
    };
    s.object_hidden_by_robot = hidden(s.object.position) || hidden(tracked);
  }
  s.object_radius = radius_;
  if (std::isfinite(yaw_)) {
    s.object_yaw = yaw_;
    s.object_yaw_age = std::max(0.0, now - yaw_stamp_);
  }
  s.radius_from_image = have_footprint_;
  s.radius_note = radius_note_;
  return s;
}

}  // namespace cp::perception
