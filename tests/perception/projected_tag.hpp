#pragma once
// A detection as libapriltag would report a tag at T_optical_tag seen by the
// camera `cam`: exact projection of its corners, Gaussian pixel noise, and
// libapriltag's half-pixel convention. For the onboard tests, which need
// detections of tags the renderer does not draw (or draw in isolation).
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/camera_model.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_pose.hpp"

namespace cp::perception::testing {

inline TagDetection projectedTag(int id, double size, const Eigen::Isometry3d& T_optical_tag, const CameraModel& cam,
                                 std::mt19937& rng, double noise_px) {
  std::normal_distribution<double> n(0, noise_px);
  TagDetection d;
  d.id = id;
  d.family = "tag36h11";
  d.decision_margin = 100;
  std::vector<cv::Point3d> pc;
  for (const auto& c : tagCornersInTagFrame(size)) {
    const Eigen::Vector3d p = T_optical_tag * c;
    pc.emplace_back(p.x(), p.y(), p.z());
  }
  const auto px = cam.project(pc);
  for (std::size_t k = 0; k < 4; ++k)
    d.corners[k] = {px[k].x + kApriltagPixelOffset + n(rng), px[k].y + kApriltagPixelOffset + n(rng)};
  d.center = 0.25 * (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
  return d;
}

}  // namespace cp::perception::testing
