#include "perception/state_estimator.hpp"

#include <sstream>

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
    object_.addFix(obs.stamp, centre);
  }
}

void StateEstimator::addObservation(const OnboardObservation& obs) {
  if (obs.robot_in_world_seen) robot_.addFix(obs.stamp, obs.robot_in_world);
  if (!obs.object_seen) return;
  const RobotEstimate r = robot_.estimate(obs.stamp);
  if (!r.valid) return;
  const double tag_yaw_world = r.pose.yaw + obs.object_tag.tag_yaw;
  const cp::Vec2 tag_world = r.pose.transformToWorld(obs.object_tag.tag_centre);
  object_.addFix(obs.stamp, have_footprint_ ? footprint_.centreFromTag(tag_world, tag_yaw_world) : tag_world);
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
  s.object_radius = radius_;
  s.radius_from_image = have_footprint_;
  s.radius_note = radius_note_;
  return s;
}

}  // namespace cp::perception
