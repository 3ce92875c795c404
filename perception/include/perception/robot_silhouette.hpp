#pragma once
// The robot as the overhead camera sees it, in the plane of a lower body's
// top face. A camera that is not straight above the robot sees its body
// (0.30 m high) cover whatever lies lower on its far side from the camera's
// nadir: the silhouette of the robot's top disc falls beyond the robot's own
// footprint by (distance to the nadir) * (robot top - plane) / (camera height
// - robot top). A low object pushed away from the nadir loses the robot-side
// part of its top (its tag first, the rest further on) behind the robot:
// eval's straight path, camera 2.2 m up, loses the 0.12 m tin's tag 0.14 m
// past the nadir and the whole tin before the goal. The footprint masks this
// silhouette out of the object's region; the state estimator uses it to tell
// a tag the robot hides from one that is gone.
#include <Eigen/Core>

#include <vector>

#include "core/geometry.hpp"

namespace cp::perception {

/// What the image says about the robot, so its silhouette is not taken for
/// the object when they touch.
struct RobotSilhouette {
  bool known = false;
  cp::Vec2 centre = cp::Vec2::Zero();
  double radius = 0.23;
  double height = 0.30;  ///< top of the robot
};

/// A disc in a horizontal plane (world x, y).
struct PlaneDisc {
  cp::Vec2 centre = cp::Vec2::Zero();
  double radius = 0.0;
};

/// The robot's cross-section at height `z` (its radius grown by `margin`),
/// seen from `camera` and projected onto the plane z = `plane_height`
/// (z < camera height).
PlaneDisc robotDiscInPlane(const RobotSilhouette& robot, const Eigen::Vector3d& camera, double plane_height, double z,
                           double margin);

/// The robot's cylinder between heights `from_z` and its top, seen from the
/// camera centre `camera` (world) and projected onto the plane z =
/// `plane_height`: a point at height z lands scaled about the nadir by
/// (H - plane) / (H - z). Sampled as `samples` + 1 discs (each grown by
/// `margin`) whose union is the silhouette. Empty when the robot is unknown
/// or the camera is not above the plane and the robot.
std::vector<PlaneDisc> robotSilhouetteInPlane(const RobotSilhouette& robot, const Eigen::Vector3d& camera,
                                              double plane_height, double from_z, double margin, int samples = 8);

/// True when the robot's body, between the camera and the plane z =
/// `plane_height`, covers any point of the disc (`centre`, `radius`) of that
/// plane (a tag with its white border: its corners' circle). Allocates
/// nothing: the state estimator asks every control tick.
bool robotHidesDisc(const RobotSilhouette& robot, const Eigen::Vector3d& camera, double plane_height,
                    const cp::Vec2& centre, double radius, double margin = 0.0);

}  // namespace cp::perception
