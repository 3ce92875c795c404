#pragma once
// What the controller and the safety layer read: the robot's fused pose, the
// object's position (bounding-circle centre) and radius, each with its age, so
// that a consumer can refuse stale input. Feed it camera observations and
// odometry as they arrive, each with its own stamp; ask for the state at the
// control tick's time.
#include <limits>
#include <optional>
#include <string>

#include "perception/object_footprint.hpp"
#include "perception/object_tracker.hpp"
#include "perception/onboard_pose_estimator.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/robot_pose_filter.hpp"
#include "perception/tag_layout.hpp"

namespace cp::perception {

/// How far an onboard fix is trusted (perception.onboard): its sigma is
/// base * (1 + range^2), range in metres from the camera to the tag (the
/// PnP depth error of a tag grows with the square of its distance).
struct OnboardNoiseParams {
  double object_sigma = 0.004;          ///< m: object centre from a face tag
  double robot_position_sigma = 0.01;   ///< m: robot from anchors
  double robot_yaw_sigma = 0.01;        ///< rad: robot from anchors
  /// s: how long the object may be out of the onboard view (the robot
  /// relocating around it) before its predicted estimate counts as stale.
  double max_absence = 4.0;
};

/// The overhead camera loses a low object's top tag behind the robot's body
/// while pushing it away from the camera's nadir (robot_silhouette.hpp)
/// (perception.overhead).
struct OverheadOcclusionParams {
  /// s: how long the object may stay hidden behind the robot (its tag, where
  /// the estimate puts it, covered by the robot's silhouette) before its
  /// predicted estimate counts as stale. 0: no allowance (the tag hidden is
  /// lost as any other).
  double max_occlusion = 15.0;
};

struct StateEstimatorParams {
  RobotFilterParams robot;
  ObjectTrackerParams object;
  OnboardNoiseParams onboard;
  /// Contact prediction (an onboard camera loses the object while pushing
  /// or relocating, the overhead camera a low one behind the robot): once
  /// the object's fix is older than this (s), its estimate is kept no closer
  /// to the robot than at its last fix (nor than the discs touching), i.e. a
  /// robot that drives on pushes it along the line of centres; once the
  /// robot has come past the fix, it is the fix swept along by the robot
  /// odometry step by step, however far. <= 0: off.
  double contact_prediction_after = 0.0;
  OverheadOcclusionParams overhead;
  double robot_radius = 0.23;
  /// The object's radius until (or unless) the image gives a trustworthy one
  /// (scene `object.radius` when it is a number).
  double configured_object_radius = 0.15;
};

struct PerceptionState {
  double now = 0;
  RobotEstimate robot;
  ObjectEstimate object;
  double object_radius = 0;
  /// rad: the object's yaw at its last yaw fix (an overhead frame's top tag,
  /// an onboard frame's face or top tag), NaN before the first; not
  /// predicted between fixes (a pushed object turns little per frame).
  double object_yaw = std::numeric_limits<double>::quiet_NaN();
  double object_yaw_age = std::numeric_limits<double>::infinity();  ///< s since that fix
  bool radius_from_image = false;
  std::string radius_note;  ///< where the radius came from, or why the image's was not used
  /// The overhead camera cannot see the object's tag where the estimate
  /// puts it: the robot's body stands between (setOverheadView). The
  /// pipeline then trusts the (contact-predicted) estimate for
  /// OverheadOcclusionParams::max_occlusion.
  bool object_hidden_by_robot = false;
  /// True when either estimate is missing or older than `max_age` seconds.
  bool stale(double max_age) const {
    return !robot.valid || !object.valid || robot.age() > max_age || object.age > max_age;
  }
};

class StateEstimator {
 public:
  explicit StateEstimator(const StateEstimatorParams& params = {});

  /// Odometry; with the contact prediction on, the robot's new pose also
  /// sweeps the unseen object along (the robot cannot drive through it).
  void addOdometry(double stamp, const cp::Pose2& odom);
  FixResult addRobotFix(double stamp, const cp::Pose2& pose) { return robot_.addFix(stamp, pose); }
  FixResult addObjectFix(double stamp, const cp::Vec2& centre, double sigma = 0.0);
  /// An overhead frame's observation: the robot fix, and the object's centre
  /// from its tag carried by the footprint's tag offset (the tag itself when
  /// no trustworthy footprint was set).
  void addObservation(const OverheadObservation& obs);
  /// An onboard frame's observation: the robot's world pose from anchors (when
  /// seen) as a fix, and the object's centre (robot frame) placed in the
  /// world through the robot's estimate at the frame's stamp, each with the
  /// noise of its range (OnboardNoiseParams). Without a robot estimate the
  /// object is skipped (its world position is unknown).
  void addObservation(const OnboardObservation& obs);
  /// Adopts a footprint estimate: a trustworthy one sets the radius and the
  /// tag-to-centre offset; an untrustworthy one keeps the configured radius
  /// and records why.
  void setFootprint(const ObjectFootprint& footprint);
  /// The overhead camera's centre (world) and the object tag's plane and
  /// size: state() then says whether the robot hides that tag
  /// (PerceptionState::object_hidden_by_robot). `robot_height` is the top of
  /// the robot's body (its tag's height).
  void setOverheadView(const Eigen::Vector3d& camera, double robot_height, const TagMount& object_tag);

  PerceptionState state(double now) const;

  const RobotPoseFilter& robotFilter() const { return robot_; }
  const ObjectTracker& objectTracker() const { return object_; }

 private:
  void noteObjectFix(double stamp);
  /// A yaw fix of the object (world, rad) taken at `stamp`.
  void noteObjectYaw(double stamp, double yaw);
  /// `object` moved out of the way of the robot at `robot` (contact distance).
  cp::Vec2 pushedByRobot(const cp::Vec2& object, const cp::Pose2& robot) const;

  StateEstimatorParams p_;
  double contact_distance_ = -1;  ///< robot-object distance at the last object fix (contact prediction)
  cp::Vec2 contact_bearing_ = cp::Vec2::UnitX();  ///< robot frame, towards the object at the last fix
  cp::Vec2 swept_ = cp::Vec2::Zero();  ///< world: the last fix swept along by the robot since (contact prediction)
  RobotPoseFilter robot_;
  ObjectTracker object_;
  struct OverheadView {
    Eigen::Vector3d camera = Eigen::Vector3d::Zero();
    double robot_height = 0, tag_height = 0, tag_reach = 0;  ///< tag_reach: its black square's corners' circle
  };
  std::optional<OverheadView> overhead_;
  double yaw_ = std::numeric_limits<double>::quiet_NaN();  ///< the object's yaw at its last yaw fix
  double yaw_stamp_ = 0;
  cp::Vec2 tag_offset_ = cp::Vec2::Zero();  ///< world: the object tag's centre minus the object's, at the last overhead fix
  bool have_footprint_ = false;
  ObjectFootprint footprint_;
  double radius_;
  std::string radius_note_;
};

}  // namespace cp::perception
