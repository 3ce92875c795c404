#pragma once
// People and other untagged things that move, found in the overhead camera's
// image: the foreground against the background, sampled on a raster of the
// floor, without shadows and without the robot's and the object's
// silhouettes (their known discs, grown a little), cut into blobs, each
// given an obstacle disc on the floor.
//
// The disc does not depend on how tall the mover is. A camera that is not
// straight above a person sees their body reach from the floor up, and on
// the floor raster every horizontal slice of the body lands scaled about the
// camera's nadir N: the blob starts at the body's near edge on the floor
// (nothing hides it) and widens outwards between the two tangent rays from
// N to the body. For a body of half-width w and half-depth a along the
// bearing from N, with its centre at distance d:
//     near edge n = d - a,   sin(half angle) = w / d.
// A disc (a = w = R) gives R = n s / (1 - s), d = n + R. A person is wider
// across the way they face than deep (depth_share, 0.55 for shoulders); when
// the heading is known (a walking track's), a and w follow from it
// (moverDisc). Straight under the camera (the blob holds the nadir) the
// top's plane (top_height) is used instead.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "perception/camera_model.hpp"
#include "perception/mover_params.hpp"

namespace cp::perception {

/// A body that is known and not a mover (the robot, the object): a vertical
/// cylinder on the floor, masked out with its silhouette.
struct KnownBody {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;  ///< m
  double height = 0.0;  ///< m, its top
};

/// One foreground blob on the floor and what it says about the mover.
struct MoverBlob {
  Vec2 bearing = Vec2(1, 0);     ///< unit, from the nadir to the blob (the bisector of its angular extent)
  double near = 0.0;             ///< m, its nearest point to the nadir along `bearing`
  double sin_half_angle = 0.0;   ///< of its angular extent seen from the nadir
  bool under_camera = false;     ///< it holds the nadir: the disc comes from the top's plane
  Vec2 position = Vec2::Zero();  ///< m, the disc's centre (as a disc, heading unknown)
  double radius = 0.0;           ///< m
  double area = 0.0;             ///< m^2 of floor raster it covers
};

class MoverDetector {
 public:
  /// The overhead camera and its pose over the floor. Throws cp::InputError
  /// when the camera does not look down at the floor.
  MoverDetector(const CameraModel& camera, const Eigen::Isometry3d& T_world_camera, const MoverVisionParams& params);

  /// The empty scene (the same size as the frames).
  void setBackground(const cv::Mat& frame);
  bool hasBackground() const { return !background_.empty(); }
  /// No background image: a frame fills in the cells no `known` body covers
  /// that have none yet (the robot's and the object's start are learned once
  /// they have left it, never as a ghost of them), and every
  /// `learn_period` moves the others one grey level towards what it shows
  /// (a person who stands still longer than their contrast in grey levels
  /// times learn_period fades into it; so does anything left behind).
  void learn(const cv::Mat& frame, double stamp, const std::vector<KnownBody>& known);

  /// The blobs of `frame` that are none of `known`.
  std::vector<MoverBlob> detect(const cv::Mat& frame, const std::vector<KnownBody>& known) const;

  /// The floor mask of the last detect() (255: a mover's cell), for tests and figures.
  const cv::Mat& lastMask() const { return last_mask_; }
  const Eigen::Vector3d& cameraCentre() const { return centre_; }

 private:
  Vec2 cellCentre(int row, int col) const;
  cv::Mat warp(const cv::Mat& frame) const;

  MoverVisionParams params_;
  Eigen::Vector3d centre_;
  Vec2 origin_ = Vec2::Zero();  ///< world position of cell (0, 0)'s corner
  cv::Mat map_x_, map_y_;       ///< per cell: its pixel (CV_32F; -1: not in the image)
  cv::Mat valid_;               ///< CV_8U, 255 where a cell is in the image
  cv::Size image_size_;
  /// Paints the known bodies' silhouettes (grown by mask_margin) into `mask` as 0.
  void maskOut(cv::Mat& mask, const std::vector<KnownBody>& known) const;

  cv::Mat background_;          ///< warped onto the raster (CV_8UC3)
  cv::Mat learned_;             ///< CV_8U, 255 where background_ holds the empty floor
  double last_learn_ = -1e300;
  mutable cv::Mat last_mask_;
};

/// The disc of a blob for a person facing `heading` (unit; none: a disc of
/// the blob's width), from the camera centre `camera`.
std::optional<std::pair<Vec2, double>> moverDisc(const MoverBlob& blob, const Eigen::Vector3d& camera,
                                                 const std::optional<Vec2>& heading, const MoverVisionParams& params);

}  // namespace cp::perception
