#include "perception/floor_pose.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <Eigen/Dense>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "perception/tag_pose.hpp"

namespace cp::perception {

Eigen::Isometry3d anchorPose(const AnchorTag& a) { return a.pose(); }

namespace {
// True when the points lie on one plane (floor anchors only, or a single
// wall tag): IPPE wants that; anchors on the floor and on walls do not.
bool coplanar(const std::vector<cv::Point3d>& pts) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) M.row(static_cast<Eigen::Index>(i)) << pts[i].x, pts[i].y, pts[i].z;
  const Eigen::MatrixXd centred = M.rowwise() - M.colwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  return svd.singularValues()(2) < 1e-6 * std::max(1.0, svd.singularValues()(0));
}
}  // namespace

FloorCalibration loadFloorCalibration(const std::filesystem::path& file) {
  const YamlReader r = YamlReader::fromFile(file);
  if (!r.has("T_world_camera")) r.fail("T_world_camera", "missing");
  std::vector<double> data;
  std::string key = "T_world_camera";
  if (r.node()["T_world_camera"].IsMap()) {
    const YamlReader m = r.child("T_world_camera");
    data = m.get<std::vector<double>>("data");
    key = "T_world_camera.data";
  } else {
    data = r.get<std::vector<double>>("T_world_camera");
  }
  if (data.size() != 16) r.fail(key, "expected 16 numbers (4x4 row-major), got " + std::to_string(data.size()));
  for (double v : data)
    if (!std::isfinite(v)) r.fail(key, "contains a non-finite number");
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = data[static_cast<std::size_t>(i)];
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) r.fail(key, "last row must be 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-4 || R.determinant() < 0.0)
    r.fail(key, "rotation part is not a proper rotation");
  // m, the camera's place in the world (the map's frame): a room, not a city.
  if (!(M.topRightCorner<3, 1>().cwiseAbs().maxCoeff() <= 1e3)) r.fail(key, "translation must lie within +-1000 m");
  FloorCalibration c;
  c.T_world_camera.matrix() = M;
  // Re-orthonormalise: the file keeps ~1e-9 rounding of a proper rotation.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  c.T_world_camera.linear() = svd.matrixU() * svd.matrixV().transpose();
  // px, what the calibration measured; beyond 1e4 px no camera's image holds the error.
  c.reprojection_error_px = r.number("reprojection_error_px", 0.0, 0.0, 1e4);
  c.anchor_ids = r.get<std::vector<int>>("anchor_ids", {});
  return c;
}

void saveFloorCalibration(const FloorCalibration& c, const std::filesystem::path& file) {
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Key << "T_world_camera" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "rows" << YAML::Value << 4 << YAML::Key << "cols" << YAML::Value << 4;
  std::vector<double> data;
  for (int i = 0; i < 16; ++i) data.push_back(c.T_world_camera.matrix()(i / 4, i % 4));
  e << YAML::Key << "data" << YAML::Value << YAML::Flow << data << YAML::EndMap;
  e << YAML::Key << "reprojection_error_px" << YAML::Value << c.reprojection_error_px;
  e << YAML::Key << "anchor_ids" << YAML::Value << YAML::Flow << c.anchor_ids;
  e << YAML::EndMap;
  writeFileAtomically(file, std::string(e.c_str()) + "\n");
}

FloorCalibration estimateFloorFromAnchors(const std::vector<TagDetection>& detections, const TagLayout& layout,
                                          const CameraModel& camera) {
  std::vector<cv::Point3d> world;
  std::vector<cv::Point2d> pixels;
  FloorCalibration calib;
  for (const auto& d : detections) {
    if (!d.family.empty() && d.family != layout.family) continue;
    const AnchorTag* a = layout.findAnchor(d.id);
    if (!a) continue;
    const Eigen::Isometry3d T = anchorPose(*a);
    const auto corners = tagCornersInTagFrame(a->size);
    for (std::size_t k = 0; k < 4; ++k) {
      const Eigen::Vector3d w = T * corners[k];
      world.emplace_back(w.x(), w.y(), w.z());
      pixels.push_back(openCvPixel(d.corners[k]));
    }
    calib.anchor_ids.push_back(d.id);
  }
  if (world.empty()) {
    std::string ids;
    for (const auto& a : layout.anchors) ids += (ids.empty() ? "" : ", ") + std::to_string(a.id);
    throw InputError("no anchor tag in view (scene anchors: " + (ids.empty() ? std::string("none") : ids) + ")");
  }
  const std::vector<cv::Point2d> ideal = camera.undistortPixels(pixels);
  cv::Mat rvec, tvec;
  // Anchors on one plane (the floor, or one wall tag): the planar IPPE
  // solution is a good start for any number of them; anchors on several
  // planes: SQPnP (global, any 3-D layout). LM then polishes over every corner.
  cv::solvePnP(world, ideal, camera.K(), cv::noArray(), rvec, tvec, false,
               coplanar(world) ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_SQPNP);
  cv::solvePnPRefineLM(world, ideal, camera.K(), cv::noArray(), rvec, tvec);
  std::vector<cv::Point2d> reproj;
  cv::projectPoints(world, rvec, tvec, camera.K(), camera.D(), reproj);
  double sq = 0;
  for (std::size_t i = 0; i < reproj.size(); ++i) {
    const cv::Point2d e = reproj[i] - pixels[i];
    sq += e.dot(e);
  }
  calib.reprojection_error_px = std::sqrt(sq / static_cast<double>(reproj.size()));
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::cv2eigen(R, Re);
  cv::cv2eigen(tvec, te);
  Eigen::Isometry3d T_camera_world = Eigen::Isometry3d::Identity();
  T_camera_world.linear() = Re;
  T_camera_world.translation() = te;
  calib.T_world_camera = T_camera_world.inverse();
  if (!calib.T_world_camera.matrix().allFinite()) throw InputError("anchor pose estimation failed (non-finite result)");
  return calib;
}

}  // namespace cp::perception
