#pragma once
// The object's bounding circle from the overhead image (the paper assumes "the
// system is able to approximate the radius r_O of the bounding circle").
//
// Foreground against a background model is sampled on a raster in the plane of
// the object's top face (its tag's height) around the tag; the connected
// region holding the tag is the object seen from above. A camera not straight
// above the object also sees the side walls facing it; for a vertical-walled
// object they widen the region towards the camera's nadir by
// (distance to nadir) * top_height / camera_height, which a morphological
// erosion along that direction removes. The minimum enclosing circle of what
// remains is the bounding circle; its centre (not the tag) is the object's
// position.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "perception/background_model.hpp"
#include "perception/camera_model.hpp"
#include "perception/robot_silhouette.hpp"

namespace cp::perception {

struct FootprintParams {
  /// Largest bounding radius searched for around the tag (m). A region that
  /// reaches this far is a leak (shadow, obstacle, robot) and is not trusted.
  double search_radius = 0.6;
  /// Cell size of the top-face raster (m). Finer than the image's footprint
  /// of a pixel gains nothing; 4 mm suits a 1280x720 camera 3 m up.
  double resolution = 0.004;
  /// Opening radius (cells) that removes isolated noise pixels before the
  /// region is taken.
  int open_radius_cells = 1;
  /// Extra margin around the robot's silhouette that is masked out (m).
  double robot_margin = 0.02;
  /// The region must fill at least this fraction of its bounding circle: a
  /// thin sliver is a segmentation failure, not an object.
  double min_fill = 0.12;
  /// Trustworthy estimates (consecutive frames of the still object) whose
  /// median is the footprint: one frame's camera noise moves an edge cell,
  /// and with it the bounding circle, by a few mm.
  int frames = 5;
};

struct ObjectFootprint {
  bool trustworthy = false;
  /// Why it is (not) trusted, for the log and the operator.
  std::string reason;
  cp::Vec2 centre = cp::Vec2::Zero();  ///< bounding-circle centre, world, floor plane
  double radius = 0.0;                 ///< m; the configured fallback when not trustworthy
  /// Bounding centre minus tag centre, world frame, at this frame.
  cp::Vec2 offset_world = cp::Vec2::Zero();
  /// The same offset in the tag's planar frame (x along the tag's top), which
  /// stays fixed on the object as it turns: centre = tag + R(tag_yaw) * offset_tag.
  cp::Vec2 offset_tag = cp::Vec2::Zero();
  double fill = 0.0;      ///< region area / circle area
  int region_cells = 0;

  /// The bounding centre for a later tag fix of the same object.
  cp::Vec2 centreFromTag(const cp::Vec2& tag_centre, double tag_yaw) const;
};

/// Estimates the object's footprint. `tag_centre` / `tag_yaw` are the object
/// tag's fix in the world (OverheadObservation::object_tag), `top_height` the
/// tag's height. When the segmentation is not trustworthy the result carries
/// `fallback_radius`, centre = tag centre and the reason.
ObjectFootprint estimateObjectFootprint(const cv::Mat& frame, const BackgroundModel& background,
                                        const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                                        const cp::Vec2& tag_centre, double tag_yaw, double top_height,
                                        const RobotSilhouette& robot, double fallback_radius,
                                        const FootprintParams& params = {});

/// The component-wise median of trustworthy estimates (radius, offset in the
/// tag's frame), with the centre and world offset of the last of them.
/// Throws cp::InputError when `estimates` is empty.
ObjectFootprint medianFootprint(const std::vector<ObjectFootprint>& estimates);

}  // namespace cp::perception
