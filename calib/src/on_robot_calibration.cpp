#include "calib/on_robot_calibration.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <tuple>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_pose.hpp"

namespace cp::calib {

Eigen::Isometry3d CameraBodyPose::opticalPose() const { return cameraOpticalPose(x, y, z, roll, pitch, yaw); }

CameraBodyPose bodyPoseFromOptical(const Eigen::Isometry3d& T_robot_optical) {
  const Eigen::Isometry3d body = T_robot_optical * bodyToOptical().inverse();
  const Eigen::Matrix3d& R = body.linear();
  CameraBodyPose p;
  p.x = body.translation().x();
  p.y = body.translation().y();
  p.z = body.translation().z();
  // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch).
  p.pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  p.yaw = std::atan2(R(1, 0), R(0, 0));
  p.roll = std::atan2(R(2, 1), R(2, 2));
  return p;
}

Eigen::Isometry3d robotOnFloor(const Pose2& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  return T;
}

std::vector<TagMount3d> worldAnchors(const perception::TagLayout& layout) {
  std::vector<TagMount3d> out;
  for (const auto& a : layout.anchors) out.push_back({a.id, a.size, perception::anchorPose(a)});
  return out;
}

namespace {

/// Every corner of the chosen views, carried into the robot frame of its view.
struct PointSet {
  std::vector<cv::Point3d> robot;
  std::vector<cv::Point2d> pixels;  // as seen (distorted)
  std::vector<std::size_t> view;    // index of the view each corner came from
};

PointSet gather(const std::vector<RobotView>& views, std::size_t skip = std::numeric_limits<std::size_t>::max()) {
  PointSet s;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (i == skip) continue;
    const Eigen::Isometry3d T_robot_world = robotOnFloor(views[i].robot).inverse();
    for (const auto& a : views[i].anchors)
      for (std::size_t k = 0; k < 4; ++k) {
        const Eigen::Vector3d p = T_robot_world * a.world[k];
        s.robot.emplace_back(p.x(), p.y(), p.z());
        s.pixels.push_back(a.pixels[k]);
        s.view.push_back(i);
      }
  }
  return s;
}

struct Fit {
  cv::Mat rvec, tvec;  // T_optical_robot
  double rms = std::numeric_limits<double>::infinity();
};

std::vector<cv::Point2d> reproject(const std::vector<cv::Point3d>& pts, const Fit& f,
                                   const perception::CameraModel& camera) {
  std::vector<cv::Point2d> px;
  cv::projectPoints(pts, f.rvec, f.tvec, camera.K(), camera.D(), px);
  return px;
}

/// RMS distance between seen and reprojected corners (of one view, or all).
double rmsError(const PointSet& s, const std::vector<cv::Point2d>& reproj,
                std::size_t only_view = std::numeric_limits<std::size_t>::max()) {
  double sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.pixels.size(); ++i) {
    if (only_view != std::numeric_limits<std::size_t>::max() && s.view[i] != only_view) continue;
    const cv::Point2d e = reproj[i] - s.pixels[i];
    sq += e.dot(e);
    ++n;
  }
  return n > 0 ? std::sqrt(sq / n) : 0.0;
}

bool allInFront(const PointSet& s, const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  for (const auto& p : s.robot) {
    const cv::Mat q = R * cv::Mat(cv::Vec3d(p.x, p.y, p.z)) + tvec;
    if (!(q.at<double>(2) > 0.0)) return false;
  }
  return true;
}

bool coplanar(const std::vector<cv::Point3d>& pts) {
  Eigen::MatrixXd m(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) m.col(static_cast<Eigen::Index>(i)) << pts[i].x, pts[i].y, pts[i].z;
  const Eigen::MatrixXd centred = m.colwise() - m.rowwise().mean();
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  return sv(2) <= 1e-9 * sv(0);
}

/// The joint PnP. Starts: both planar IPPE solutions (anchors on the floor
/// are coplanar in the robot frame too, and a planar target has two
/// near-equal poses when seen from afar) and SQPnP (any geometry, walls as
/// well); each is polished by Levenberg-Marquardt on the distorted pixels and
/// the best start whose corners all lie in front of the camera wins.
Fit fitPose(const PointSet& s, const perception::CameraModel& camera) {
  const std::vector<cv::Point2d> ideal = camera.undistortPixels(s.pixels);
  std::vector<cv::Mat> rvecs, tvecs;
  const auto addStarts = [&](int method) {
    std::vector<cv::Mat> r, t;
    try {
      cv::solvePnPGeneric(s.robot, ideal, camera.K(), cv::noArray(), r, t, false,
                          static_cast<cv::SolvePnPMethod>(method));
    } catch (const cv::Exception&) {
      return;  // this start does not apply to the geometry; the other may
    }
    rvecs.insert(rvecs.end(), r.begin(), r.end());
    tvecs.insert(tvecs.end(), t.begin(), t.end());
  };
  if (s.robot.size() >= 4 && coplanar(s.robot)) addStarts(cv::SOLVEPNP_IPPE);
  addStarts(cv::SOLVEPNP_SQPNP);
  Fit best;
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    Fit f;
    rvecs[i].convertTo(f.rvec, CV_64F);
    tvecs[i].convertTo(f.tvec, CV_64F);
    cv::solvePnPRefineLM(s.robot, s.pixels, camera.K(), camera.D(), f.rvec, f.tvec);
    if (!cv::checkRange(f.rvec) || !cv::checkRange(f.tvec) || !allInFront(s, f.rvec, f.tvec)) continue;
    f.rms = rmsError(s, reproject(s.robot, f, camera));
    if (f.rms < best.rms) best = f;
  }
  return best;
}

Eigen::Isometry3d toIsometry(const Fit& f) {
  cv::Mat R;
  cv::Rodrigues(f.rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::cv2eigen(R, Re);
  cv::cv2eigen(f.tvec, te);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Re;
  T.translation() = te;
  return T;
}

Fit fromIsometry(const Eigen::Isometry3d& T) {
  Fit f;
  cv::Mat R, t;
  cv::eigen2cv(Eigen::Matrix3d(T.linear()), R);
  cv::eigen2cv(Eigen::Vector3d(T.translation()), t);
  cv::Rodrigues(R, f.rvec);
  f.tvec = t;
  return f;
}

/// Covariance of the six body-pose numbers: sigma^2 (J^T J)^-1 with J the
/// derivative of the reprojected corners by (x, y, z, roll, pitch, yaw),
/// taken numerically in exactly the numbers the scene gets. Returns false when
/// J^T J is singular: the corners do not fix every degree of freedom.
bool bodyPoseCovariance(const PointSet& s, const CameraBodyPose& p, const perception::CameraModel& camera,
                        double sigma_px, Eigen::Matrix<double, 6, 6>& cov) {
  const auto residualsAt = [&](const std::array<double, 6>& q) {
    const CameraBodyPose b{q[0], q[1], q[2], q[3], q[4], q[5]};
    return reproject(s.robot, fromIsometry(b.opticalPose().inverse()), camera);
  };
  const std::array<double, 6> q0{p.x, p.y, p.z, p.roll, p.pitch, p.yaw};
  const Eigen::Index rows = 2 * static_cast<Eigen::Index>(s.robot.size());
  Eigen::MatrixXd J(rows, 6);
  constexpr double h = 1e-6;  // m and rad: far below any meaningful change
  for (int j = 0; j < 6; ++j) {
    auto plus = q0, minus = q0;
    plus[static_cast<std::size_t>(j)] += h;
    minus[static_cast<std::size_t>(j)] -= h;
    const auto a = residualsAt(plus), b = residualsAt(minus);
    for (std::size_t i = 0; i < a.size(); ++i) {
      J(2 * static_cast<Eigen::Index>(i), j) = (a[i].x - b[i].x) / (2 * h);
      J(2 * static_cast<Eigen::Index>(i) + 1, j) = (a[i].y - b[i].y) / (2 * h);
    }
  }
  const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(JtJ);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues()(0) > 1e-12 * eig.eigenvalues()(5))) return false;
  cov = sigma_px * sigma_px * JtJ.inverse();
  return cov.allFinite();
}

std::string ids(const std::vector<int>& v) {
  std::string s;
  for (int id : v) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace

OnRobotResult solveOnRobot(const std::vector<RobotView>& views, const perception::CameraModel& camera,
                           const OnRobotParams& params) {
  const PointSet all = gather(views);
  if (all.robot.empty())
    throw InputError("no anchor tag in any of the " + std::to_string(views.size()) +
                     " views: nothing to calibrate the camera on the robot from");
  OnRobotResult r;
  r.corners = static_cast<int>(all.robot.size());
  const Fit fit = fitPose(all, camera);
  char buf[512];
  if (!std::isfinite(fit.rms)) {
    r.refusal = "no camera pose puts the anchors in front of the camera: check the robot poses and the anchors' "
                "poses in the scene";
    r.reprojection_error_px = std::numeric_limits<double>::infinity();
    return r;
  }
  const Eigen::Isometry3d T_optical_robot = toIsometry(fit);
  r.T_robot_optical = T_optical_robot.inverse();
  r.on_robot = bodyPoseFromOptical(r.T_robot_optical);
  r.reprojection_error_px = fit.rms;

  const auto reproj = reproject(all.robot, fit, camera);
  std::set<std::tuple<long, long, long>> poses;  // distinct robot poses, to the mm / mrad
  for (std::size_t i = 0; i < views.size(); ++i) {
    RobotViewReport v;
    v.source = views[i].source;
    v.robot = views[i].robot;
    for (const auto& a : views[i].anchors) v.anchor_ids.push_back(a.id);
    v.rms_px = rmsError(all, reproj, i);
    r.views.push_back(v);
    if (!views[i].anchors.empty())
      poses.insert({std::lround(1000 * views[i].robot.x), std::lround(1000 * views[i].robot.y),
                    std::lround(1000 * views[i].robot.yaw)});
  }
  if (views.size() >= 3)
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (views[i].anchors.empty()) continue;
      const PointSet others = gather(views, i);
      if (others.robot.empty()) continue;
      const Fit f = fitPose(others, camera);
      if (!std::isfinite(f.rms)) continue;
      r.views[i].leave_one_out_px = rmsError(all, reproject(all.robot, f, camera), i);
    }

  // Uncertainty at the larger of the assumed and the measured corner noise
  // (per coordinate; 2N measurements, 6 unknowns).
  const double dof = std::max(1.0, 2.0 * r.corners - 6.0);
  const double measured = r.reprojection_error_px * std::sqrt(r.corners / dof);
  Eigen::Matrix<double, 6, 6> cov;
  const bool constrained =
      bodyPoseCovariance(all, r.on_robot, camera, std::max(params.corner_noise_px, measured), cov);
  if (constrained) {
    const auto sd = [&](int k) { return std::sqrt(std::max(0.0, cov(k, k))); };
    r.standard_deviation = {sd(0), sd(1), sd(2), sd(3), sd(4), sd(5)};
  } else {
    const double inf = std::numeric_limits<double>::infinity();
    r.standard_deviation = {inf, inf, inf, inf, inf, inf};
  }

  if (poses.size() < 2)
    r.warnings.emplace_back(
        "all views were taken at one robot pose: nothing checks that pose, and an error in it passes into on_robot "
        "unseen; views at 2 or more robot poses check each other");

  const auto addRefusal = [&](const std::string& why) { r.refusal += (r.refusal.empty() ? "" : "; ") + why; };
  if (r.reprojection_error_px > params.max_reprojection_px) {
    std::snprintf(buf, sizeof buf, "RMS reprojection error %.2f px exceeds the limit of %.2f px (--max-error)",
                  r.reprojection_error_px, params.max_reprojection_px);
    addRefusal(buf);
  }
  std::string bad_views;
  for (const auto& v : r.views)
    if (v.rms_px > params.max_view_error_px) {
      std::snprintf(buf, sizeof buf, "%s%s (%.2f px)", bad_views.empty() ? "" : ", ", v.source.c_str(), v.rms_px);
      bad_views += buf;
    }
  if (!bad_views.empty()) {
    std::snprintf(buf, sizeof buf, "views reprojecting more than %.2f px off (--max-view-error): ",
                  params.max_view_error_px);
    addRefusal(buf + bad_views);
  }
  if (!r.refusal.empty()) {
    if (views.size() >= 3) {
      const auto worst = std::max_element(r.views.begin(), r.views.end(), [](const auto& a, const auto& b) {
        return a.leave_one_out_px < b.leave_one_out_px;
      });
      std::snprintf(buf, sizeof buf,
                    "; view %s disagrees most with the others (%.1f px off under the camera pose from the others): "
                    "check its robot pose (x, y, yaw), that the robot stood still, and the anchors it sees (%s)",
                    worst->source.c_str(), worst->leave_one_out_px, ids(worst->anchor_ids).c_str());
      r.refusal += buf;
    } else if (views.size() == 2) {
      r.refusal += "; with two views the wrong one cannot be told: check both robot poses, or add a third view";
    } else {
      r.refusal += "; check the anchors' poses and sizes in the scene and the intrinsics";
    }
  }
  const double deg = 180.0 / M_PI;
  const auto& s = r.standard_deviation;
  const double pos_sd = std::max({s.x, s.y, s.z});
  const double ang_sd = deg * std::max({s.roll, s.pitch, s.yaw});
  if (!constrained) {
    addRefusal("the views cannot fix the camera pose (the corners leave a direction of it free): add anchors or "
               "views at other robot poses");
  } else if (r.refusal.empty() && (pos_sd > params.max_position_sd_m || ang_sd > params.max_angle_sd_deg)) {
    // (Only when the fit itself is good: a large residual inflates the
    // uncertainty too, and is already the reason to refuse.)
    std::snprintf(buf, sizeof buf,
                  "the views constrain the camera pose too weakly: 1-sigma x %.1f, y %.1f, z %.1f mm, roll %.2f, "
                  "pitch %.2f, yaw %.2f deg (limits %.1f mm, %.2f deg; --max-position-sd, --max-angle-sd): add "
                  "views at other robot poses, or anchors nearer the camera",
                  1000 * s.x, 1000 * s.y, 1000 * s.z, deg * s.roll, deg * s.pitch, deg * s.yaw,
                  1000 * params.max_position_sd_m, params.max_angle_sd_deg);
    addRefusal(buf);
  }
  return r;
}

// ---------------------------------------------------------------- the images

OnRobotCalibrator::OnRobotCalibrator(const perception::TagLayout& layout, const CameraIntrinsics& intrinsics,
                                     OnRobotParams params)
    : family_(layout.family), anchors_(worldAnchors(layout)), camera_(intrinsics), params_(std::move(params)) {
  if (anchors_.empty())
    throw InputError("tags.anchors: the scene has no anchor tags; the on-robot calibration needs at least one tag at "
                     "a known world pose in the camera's view");
  params_.detector.family = family_;
  detector_ = std::make_unique<perception::TagDetector>(params_.detector);
}

OnRobotCalibrator::~OnRobotCalibrator() = default;

const RobotView& OnRobotCalibrator::addView(const cv::Mat& frame, const Pose2& robot, const std::string& source) {
  const auto& in = camera_.intrinsics();
  if (frame.empty()) throw InputError(source + ": empty or unreadable image");
  if (frame.cols != in.width || frame.rows != in.height)
    throw InputError(source + ": image is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                     " but the intrinsics are for " + std::to_string(in.width) + "x" + std::to_string(in.height));
  if (!isFinite(robot)) throw InputError(source + ": the robot pose is not finite");
  RobotView v;
  v.source = source;
  v.robot = robot;
  for (const auto& d : detector_->detect(frame)) {
    const auto a = std::find_if(anchors_.begin(), anchors_.end(), [&](const TagMount3d& m) { return m.id == d.id; });
    if (a == anchors_.end()) continue;
    if (d.hamming > params_.max_hamming || d.decision_margin < params_.min_decision_margin) continue;
    AnchorSighting s;
    s.id = d.id;
    const auto corners = perception::tagCornersInTagFrame(a->size);
    for (std::size_t k = 0; k < 4; ++k) {
      s.world[k] = a->T_parent_tag * corners[k];
      s.pixels[k] = perception::openCvPixel(d.corners[k]);
    }
    v.anchors.push_back(s);
  }
  if (v.anchors.empty()) {
    std::vector<int> all;
    for (const auto& a : anchors_) all.push_back(a.id);
    throw InputError(source + ": no anchor tag (" + family_ + " ids " + ids(all) +
                     ") in view: is the camera looking at an anchor, close enough and lit, and is tags.family right?");
  }
  views_.push_back(std::move(v));
  return views_.back();
}

cv::Mat OnRobotCalibrator::drawResult(const cv::Mat& frame, std::size_t index, const OnRobotResult& r) const {
  cv::Mat img;
  if (frame.channels() == 1) cv::cvtColor(frame, img, cv::COLOR_GRAY2BGR);
  else img = frame.clone();
  const RobotView& v = views_.at(index);
  const Eigen::Isometry3d T_optical_world = r.T_robot_optical.inverse() * robotOnFloor(v.robot).inverse();
  for (const auto& a : anchors_) {
    std::vector<cv::Point3d> pts;
    bool front = true;
    for (const auto& c : perception::tagCornersInTagFrame(a.size)) {
      const Eigen::Vector3d p = T_optical_world * (a.T_parent_tag * c);
      front = front && p.z() > 0.05;
      pts.emplace_back(p.x(), p.y(), p.z());
    }
    if (!front) continue;
    const auto px = camera_.project(pts);
    for (std::size_t k = 0; k < 4; ++k) cv::line(img, px[k], px[(k + 1) % 4], {0, 0, 255}, 2, cv::LINE_AA);
    cv::putText(img, "anchor " + std::to_string(a.id), px[3] + cv::Point2d(4, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                {0, 255, 255}, 1, cv::LINE_AA);
  }
  for (const auto& s : v.anchors)
    for (const auto& c : s.pixels) cv::circle(img, c, 4, {0, 255, 0}, 1, cv::LINE_AA);
  char text[160];
  std::snprintf(text, sizeof text, "view %.2f px, all %.2f px%s", index < r.views.size() ? r.views[index].rms_px : 0.0,
                r.reprojection_error_px, r.acceptable() ? "" : "  REFUSED");
  cv::putText(img, text, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(img, text, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {255, 255, 255}, 1, cv::LINE_AA);
  return img;
}

// ---------------------------------------------------------------- the output

namespace {
void emitPose(YAML::Emitter& e, const CameraBodyPose& p) {
  e << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "x" << YAML::Value << p.x << YAML::Key << "y" << YAML::Value << p.y;
  e << YAML::Key << "z" << YAML::Value << p.z << YAML::Key << "roll" << YAML::Value << p.roll;
  e << YAML::Key << "pitch" << YAML::Value << p.pitch << YAML::Key << "yaw" << YAML::Value << p.yaw;
  e << YAML::EndMap;
}

/// Rounds to 1e-6 (a micrometre, a microradian): the file keeps what the
/// calibration can know, not binary noise.
double round6(double v) { return std::round(v * 1e6) / 1e6; }
CameraBodyPose round6(const CameraBodyPose& p) {
  return {round6(p.x), round6(p.y), round6(p.z), round6(p.roll), round6(p.pitch), round6(p.yaw)};
}
}  // namespace

void saveOnRobotCalibration(const OnRobotResult& r, const std::string& intrinsics_file,
                            const std::filesystem::path& file) {
  YAML::Emitter e;
  e.SetDoublePrecision(9);
  e << YAML::Comment("camera.on_robot from `corridor_push calibrate on-robot`: the camera's body pose in the robot "
                     "frame (REP-103, m and rad)");
  e << YAML::BeginMap;
  e << YAML::Key << "on_robot" << YAML::Value;
  emitPose(e, round6(r.on_robot));
  e << YAML::Key << "standard_deviation" << YAML::Value;
  emitPose(e, round6(r.standard_deviation));
  e << YAML::Key << "reprojection_error_px" << YAML::Value << round6(r.reprojection_error_px);
  e << YAML::Key << "corners" << YAML::Value << r.corners;
  e << YAML::Key << "intrinsics" << YAML::Value << intrinsics_file;
  e << YAML::Key << "views" << YAML::Value << YAML::BeginSeq;
  for (const auto& v : r.views) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "image" << YAML::Value << v.source;
    e << YAML::Key << "robot" << YAML::Value << YAML::Flow
      << std::vector<double>{round6(v.robot.x), round6(v.robot.y), round6(v.robot.yaw)};
    e << YAML::Key << "anchor_ids" << YAML::Value << YAML::Flow << v.anchor_ids;
    e << YAML::Key << "reprojection_error_px" << YAML::Value << round6(v.rms_px);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  writeFileAtomically(file, std::string(e.c_str()) + "\n");
}

std::string onRobotSceneLine(const CameraBodyPose& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "on_robot: {x: %.4f, y: %.4f, z: %.4f, roll: %.5f, pitch: %.5f, yaw: %.5f}", p.x, p.y,
                p.z, p.roll, p.pitch, p.yaw);
  return buf;
}

}  // namespace cp::calib
