#pragma once
// The overhead camera's view of the simulated world, for vision-in-the-loop
// runs, perception tests and overlay videos. Every pixel is ray-traced through
// the camera model (pinhole + plumb_bob / rational distortion, exactly as
// core::CameraIntrinsics defines it): the floor with the map's obstacle
// footprints and the anchor tags, the robot as a cylinder and the object as a
// prism, each with its tag on top, and the world's movers without tags (a
// person as shoulders and a darker head, a second robot as a grey disc). Pixels that show a tag or an edge of the
// robot or object are supersampled, so tag corners are sub-pixel exact (the
// bitmap is sampled through the exact plane-to-image mapping, never resampled
// from a raster). Then blur and seeded noise, and the camera effects of
// camera_effects.hpp (uneven light, motion blur, photon noise, JPEG) when
// RenderParams::effects turns them on.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera_info.hpp"
#include "core/geometry.hpp"
#include "core/occupancy_grid.hpp"
#include "sim/camera_effects.hpp"

namespace cp::sim {

class World;

/// A tag lying face up on the robot or the object (the mounting of docs/formats.md):
/// centred on the body origin plus `offset`, its top towards the body's +x
/// turned by `yaw_offset`.
struct RenderTag {
  int id = 0;
  double size = 0.16;    ///< m, edge of the black border
  /// m, height of the tag plane above the floor; the rendered robot / object
  /// top is at this height. For the object, <= 0 means ObjectSpec::height.
  double height = 0.30;
  double yaw_offset = 0.0;           ///< rad
  Vec2 offset = Vec2::Zero();        ///< m, body frame
};

/// A tag lying on the floor at a known pose (for the camera's extrinsics).
struct RenderAnchor {
  int id = 10;
  double size = 0.16;  ///< m, edge of the black border
  double x = 0.0, y = 0.0, yaw = 0.0;
};

struct RenderScene {
  /// libapriltag family: tag36h11, tag25h9, tag16h5, tagStandard41h12,
  /// tagStandard52h13, tagCircle21h7, tagCircle49h12, tagCustom48h12, tag36h10.
  std::string family = "tag36h11";
  RenderTag robot_tag{0, 0.16, 0.30, 0.0, Vec2::Zero()};
  RenderTag object_tag{1, 0.10, 0.0, 0.0, Vec2::Zero()};
  /// A room of several objects: the tag id of each of the world's objects
  /// (by index), each drawn as `object_tag` is mounted (size, offset,
  /// yaw_offset; on its own top face), the pushed one's included. Empty:
  /// only the pushed object carries a tag, `object_tag`.
  std::vector<int> room_tag_ids;
  std::vector<RenderAnchor> anchors;
};

struct RenderParams {
  double noise_sigma = 2.0;  ///< grey levels, white Gaussian pixel noise (0 = none)
  double blur_sigma = 0.6;   ///< px, Gaussian blur of the optics (0 = none)
  std::uint64_t seed = 1;    ///< noise seed; frame k of a renderer uses seed and k
  int supersampling = 4;     ///< samples per pixel side at tags and edges (1..8)
  // Colours, BGR 0..255.
  std::array<double, 3> floor_bgr{150, 150, 150};
  std::array<double, 3> obstacle_bgr{70, 80, 95};
  std::array<double, 3> robot_bgr{95, 95, 95};
  double tag_black = 25.0;   ///< grey level of the tag's black cells
  double tag_white = 235.0;  ///< grey level of the tag's white cells
  double floor_tile = 1.0;   ///< m, floor tile size (a faint checker); 0 = plain floor
  /// A real camera's artefacts; all off by default.
  CameraEffects effects;
};

class OverheadRenderer {
 public:
  /// Throws cp::InputError on bad intrinsics, an unknown tag family, a tag id
  /// outside the family, or a camera that does not look down at the floor.
  OverheadRenderer(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_world_camera,
                   const RenderScene& scene, const RenderParams& params);
  ~OverheadRenderer();
  OverheadRenderer(OverheadRenderer&&) noexcept;
  OverheadRenderer& operator=(OverheadRenderer&&) noexcept;

  /// BGR 8UC3, intrinsics.width x height: the view of `world` now (its map's
  /// obstacles, the anchors, the robot, the object, the movers), blurred
  /// and noisy. Without movers, the same image as before movers existed.
  cv::Mat render(const World& world);
  /// The same view without robot and object, with blur and noise, for
  /// background models. Uses the map of the last render() or setMap().
  cv::Mat renderBackground();
  /// Sets the map drawn by renderBackground() before any render() call.
  void setMap(const OccupancyGrid* map);

  /// Changes the camera effects from the next frame on (sim-server's stream
  /// sets its own). Throws cp::InputError on an out-of-range value.
  void setEffects(const CameraEffects& effects);
  const CameraEffects& effects() const;

  /// Pixel of a world point through the full camera model (distortion
  /// included); false when the point is behind the camera.
  bool project(const Eigen::Vector3d& p_world, cv::Point2d& pixel) const;

  /// A camera at (x, y, height) looking straight down; with yaw 0 the image's
  /// right is world +x and its up is world +y (a map view); yaw turns it.
  static Eigen::Isometry3d lookDownFrom(double x, double y, double height, double yaw = 0.0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::sim
