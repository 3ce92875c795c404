#pragma once
// The view of the simulated world from a camera fixed on the robot (a
// Robotino's /cam0), for onboard-vision runs and perception tests. Every
// pixel is ray-traced through the camera model (pinhole + plumb_bob /
// rational distortion, as core::CameraIntrinsics defines it), exactly like
// the overhead renderer: the floor (faint tile checker) with its face-up
// tags, the map's obstacles as vertical walls of `obstacle_height` (the ray
// marches through the occupancy grid), wall and furniture anchor tags, the
// object as its prism with shaded sides, its face tags and its top tag, and
// a plain background above the walls, and the world's movers without tags
// (a person as shoulders and a darker head, a second robot as a grey disc).
// The robot itself is not drawn: the camera sits on it. Tags and edges are supersampled, so tag corners are
// sub-pixel exact. Then blur, seeded noise and the camera effects.
//
// Poses follow core/tag_mount.hpp: a tag's T_parent_tag has x towards the
// right edge of its image, y towards its top edge, z out of the face; the
// camera pose on the robot is T_robot_optical (cp::cameraOpticalPose).
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera_info.hpp"
#include "core/geometry.hpp"
#include "core/tag_mount.hpp"
#include "sim/camera_effects.hpp"
#include "sim/overhead_renderer.hpp"

namespace cp::sim {

class World;

struct OnboardScene {
  /// libapriltag family (as RenderScene::family).
  std::string family = "tag36h11";
  /// Tags on the object, T_parent_tag in the OBJECT frame: origin at the
  /// object's bounding-circle centre on the floor (the point the perception
  /// reports as the object's position, the scene's object_start), axes
  /// turning with the object's yaw. Usually upright on its faces
  /// (cp::uprightTag), or face up on its top (cp::faceUpTag at z = height).
  std::vector<TagMount3d> object_tags;
  /// Anchors in the world frame: on the floor (cp::faceUpTag) or upright on
  /// walls and furniture (cp::uprightTag). Every tag is a decal: drawn where
  /// its pose puts it (on the floor, a wall, the object's face, or in free
  /// space), seen from its front only, hidden by whatever stands between.
  /// A tag up to 2 mm behind the surface it is on still shows; a wall tag
  /// must therefore sit on the face of the blocked cells (a cell edge of the
  /// map), not inside them.
  std::vector<TagMount3d> world_tags;
  /// The overhead tag on the object's top (RenderScene::object_tag, centred
  /// on the object's BODY origin plus offset), drawn too when set.
  std::optional<RenderTag> object_top_tag;
  /// m: the map's obstacles (blocked cells, and the map's edge when the
  /// world has map_border_walls) are walls and furniture of this height.
  double obstacle_height = 0.5;
  /// BGR 0..255: what the camera sees above the walls (a plain background).
  std::array<double, 3> background_bgr{205, 200, 195};
};

class OnboardRenderer {
 public:
  /// Throws cp::InputError on bad intrinsics, an unknown tag family, a tag id
  /// outside the family, a tag size <= 0, obstacle_height <= 0 or bad params.
  OnboardRenderer(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_robot_optical,
                  const OnboardScene& scene, const RenderParams& params);
  ~OnboardRenderer();
  OnboardRenderer(OnboardRenderer&&) noexcept;
  OnboardRenderer& operator=(OnboardRenderer&&) noexcept;

  /// BGR 8UC3, intrinsics.width x height: the view from the camera at the
  /// world's robot pose (on the floor) * T_robot_optical, blurred and noisy.
  /// With CameraEffects::exposure_time > 0 and a moving robot or object, the
  /// frame is the average of whole frames at sub-frame poses (costly).
  cv::Mat render(const World& world);

  /// The same frame by the reference path (the renderer's first, slow one):
  /// every sample's ray through the camera model, marched through the grid
  /// cell by cell, tested against the object and every tag. render() culls
  /// (wall faces indexed by direction from the camera, image boxes of the
  /// object and the tags) and must give the same image; the tests and the
  /// bench compare the two. Frames are numbered apart from render()'s, so
  /// the k-th of each has the same noise.
  cv::Mat renderReference(const World& world);

  /// Pixel of a world point seen by the camera when the robot is at `robot`,
  /// through the full camera model (distortion included); false when the
  /// point is behind the camera. Does not test occlusion.
  bool project(const Eigen::Vector3d& p_world, const Pose2& robot, cv::Point2d& pixel) const;

  /// The camera's optical frame in the world when the robot is at `robot`.
  Eigen::Isometry3d cameraPose(const Pose2& robot) const;

  /// The world pose of object tag `index` (OnboardScene::object_tags) in the
  /// world's current state.
  Eigen::Isometry3d objectTagPose(const World& world, std::size_t index) const;

  /// Changes the camera effects from the next frame on. Throws
  /// cp::InputError on an out-of-range value.
  void setEffects(const CameraEffects& effects);
  const CameraEffects& effects() const;

  const CameraIntrinsics& intrinsics() const;
  const OnboardScene& scene() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::sim
