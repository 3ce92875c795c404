#pragma once
// Where a tag or a camera sits in 3-D: on the floor, upright on a wall, on a
// side of the object, or a camera on the robot. One convention for the
// renderer (sim), the perception (onboard observations) and the calibration,
// so a pose written in a scene means the same to all three.
//
// Tag frame: origin at the tag's centre, x towards the right edge of its
// image, y towards its top edge (the top as libapriltag draws it), z out of
// the printed face, towards whoever reads it. A tag lying face up with yaw 0
// therefore has its top towards world +x and its right edge towards world -y
// (docs/formats.md, "Tag mounting").
//
// Camera frames: the scene gives a camera's *body* frame (REP-103: x forward,
// y left, z up); images are formed in its *optical* frame (REP-103 "_optical":
// z forward, x right, y down), which is what OpenCV and libapriltag use.
#include <Eigen/Geometry>

namespace cp {

/// A tag of known size at a known pose on its parent (world, robot, object).
struct TagMount3d {
  int id = 0;
  double size = 0.16;  ///< m, edge of the black border
  Eigen::Isometry3d T_parent_tag = Eigen::Isometry3d::Identity();
};

/// A tag lying face up at (x, y, z), its top towards `yaw` (rad).
Eigen::Isometry3d faceUpTag(double x, double y, double z, double yaw);

/// An upright tag centred at (x, y, z), its face looking along `yaw` (the
/// outward normal, rad), its top edge up.
Eigen::Isometry3d uprightTag(double x, double y, double z, double yaw);

/// The fixed rotation from a camera's body frame to its optical frame:
/// T_body_optical (optical z = body x, optical x = body -y, optical y = body -z).
Eigen::Isometry3d bodyToOptical();

/// A camera body pose {x, y, z, roll, pitch, yaw} in its parent's frame
/// (roll about x, then pitch about y, then yaw about z, i.e. R = Rz Ry Rx as
/// in REP-103 / tf; pitch > 0 looks down), returned as T_parent_optical.
Eigen::Isometry3d cameraOpticalPose(double x, double y, double z, double roll, double pitch, double yaw);

}  // namespace cp
