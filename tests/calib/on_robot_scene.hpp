#pragma once
// Test-only scene for the on-robot calibration: a camera on the robot at a
// known body pose, anchors lying on the floor, the robot standing at a few
// known poses. Views are made two ways: anchor corners projected with
// cv::projectPoints (+ seeded pixel noise), or images rendered through the
// floor renderer (floor_scene.hpp) from the camera's world pose.
#include <vector>

#include "calib/on_robot_calibration.hpp"
#include "floor_scene.hpp"

namespace cp::calib::test {

/// data/camera_onboard.yaml: the Robotino-like webcam (640x480, fx = fy =
/// 457, k1 -0.04, k2 0.008).
const CameraIntrinsics& onboardCamera();
/// The true body pose on the robot: 12 cm forward, 3 cm right, 38 cm up,
/// pitched 24 degrees down, slightly rolled and yawed.
CameraBodyPose trueOnRobot();
/// Six anchors (ids 10..15, 16 cm) on the floor around (1, 0).
std::vector<FloorTag> onRobotAnchors();
perception::TagLayout onRobotLayout();
/// Three robot poses from which the camera sees two or more anchors each.
std::vector<Pose2> robotPoses();

/// The corners of every anchor fully in view (5 px margin) from the camera at
/// `truth` on the robot at `robot`, with Gaussian noise of `sigma_px` per
/// coordinate; the view claims the robot pose `claimed`. `anchors` (world
/// poses) default to onRobotLayout()'s.
RobotView projectedView(const CameraIntrinsics& camera, const CameraBodyPose& truth, const Pose2& robot,
                        const Pose2& claimed, double sigma_px, unsigned seed, const std::string& source,
                        const std::vector<TagMount3d>& anchors = worldAnchors(onRobotLayout()));

/// The onboard view from the robot at `robot`, rendered through floorCamera()
/// (960x720) with the camera at trueOnRobot().
cv::Mat renderOnboardView(const Pose2& robot, unsigned seed);

}  // namespace cp::calib::test
