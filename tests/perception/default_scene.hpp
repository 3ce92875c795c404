#pragma once
// The default scene of data/scene.yaml, as the accuracy tests use it: the
// overhead camera (1280x720, f = 448 px, mild barrel distortion) 3 m over the
// middle of the 6 x 5 m room, robot tag 0.24 m at 0.30 m, object tag 0.16 m
// at 0.20 m, four anchors. Kept here (not read from data/) so a change of the
// demo scene cannot silently change what these tests measure.
#include <opencv2/imgproc.hpp>

#include "perception/floor_pose.hpp"
#include "perception/tag_layout.hpp"
#include "synthetic_scene.hpp"

namespace cp::perception::test {

inline TagLayout defaultLayout() {
  TagLayout l;
  l.family = "tag36h11";
  l.robot = {0, 0.24, 0.30, 0.0, cp::Vec2::Zero()};
  l.object = {1, 0.16, 0.20, 0.0, cp::Vec2::Zero()};
  l.anchors = {{10, 0.20, 0.45, 0.45, 0.0}, {11, 0.20, 5.55, 0.45, 0.0}, {12, 0.20, 2.50, 4.50, 0.0},
               {13, 0.20, 5.55, 4.55, 0.0}};
  return l;
}

inline cp::CameraIntrinsics defaultCamera(bool strong_distortion) {
  cp::CameraIntrinsics c;
  c.width = 1280;
  c.height = 720;
  c.name = "overhead";
  c.K = {448.0, 0.0, 640.0, 0.0, 448.0, 360.0, 0.0, 0.0, 1.0};
  c.D = strong_distortion ? std::vector<double>{-0.12, 0.02, 5e-4, -5e-4, 0.0}
                          : std::vector<double>{-0.02, 0.004, 0.0, 0.0, 0.0};
  return c;
}

/// Camera over the room's middle; image up = world +x... turned so the
/// room's long side (x) runs along the image's width.
inline Eigen::Isometry3d defaultCameraPose(double tilt = 0.0) {
  Eigen::Isometry3d T = lookDown(3.0, 2.5, 3.0, tilt);
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
  return T;
}

struct ScenePlacement {
  cp::Pose2 robot{1.5, 2.0, 0.3};
  bool with_robot = true;
  cp::Pose2 object{3.5, 3.0, -0.4};
  std::vector<cp::Vec2> object_body;  ///< footprint in the object's body frame (tag at the origin)
  bool with_object = true;
};

inline SynthScene makeScene(const TagLayout& l, const cp::CameraIntrinsics& cam, const Eigen::Isometry3d& T_wc,
                            const ScenePlacement& p, unsigned seed = 7) {
  SynthScene s;
  s.intrinsics = cam;
  s.T_world_camera = T_wc;
  s.noise_seed = seed;
  for (const auto& a : l.anchors) s.tags.push_back({a.id, a.size, anchorPose(a)});
  if (p.with_object) {
    s.prisms.push_back({placeFootprint(p.object_body, p.object), l.object.height, cv::Scalar(40, 90, 210)});
    s.tags.push_back({l.object.id, l.object.size, faceUpTag(p.object.x, p.object.y, l.object.height, p.object.yaw)});
  }
  if (p.with_robot) {
    s.prisms.push_back({discFootprint(p.robot.position(), 0.23), l.robot.height, cv::Scalar(95, 95, 95)});
    s.tags.push_back({l.robot.id, l.robot.size, faceUpTag(p.robot.x, p.robot.y, l.robot.height, p.robot.yaw)});
  }
  return s;
}

/// The exact bounding circle of a polygon (its vertices decide it).
inline void boundingCircle(const std::vector<cp::Vec2>& poly, cp::Vec2& centre, double& radius) {
  std::vector<cv::Point2f> pts;
  for (const auto& v : poly) pts.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
  cv::Point2f c;
  float r = 0;
  cv::minEnclosingCircle(pts, c, r);
  centre = {c.x, c.y};
  radius = r;
}

}  // namespace cp::perception::test
