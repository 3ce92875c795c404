#include "pipeline/fixed_camera_view.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "core/clock.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_prediction.hpp"

namespace cp::pipeline {

namespace {

perception::TrackerParams trackerParams(const VisionParams& p, const perception::TagLayout& layout) {
  perception::TrackerParams t = perception::liveTrackerParams(p.perception);
  for (auto* d : {&t.roi, &t.full, &t.fine}) d->family = layout.family;
  t.expected_ids = {layout.robot.id, layout.object.id};
  return t;
}

perception::DetectorParams detectorParams(const VisionParams& p, const perception::TagLayout& layout) {
  perception::DetectorParams d = p.perception.detector;
  d.family = layout.family;
  return d;
}

void addMs(double& into, double ms) { into = std::isnan(into) ? ms : into + ms; }

}  // namespace

FixedCameraView::FixedCameraView(const FixedCameraSpec& spec, const perception::TagLayout& layout,
                                 const VisionParams& params, perception::StateEstimator& state)
    : name_(spec.name),
      looks_down_(spec.looks_down),
      camera_(spec.intrinsics),
      layout_(layout),
      params_(params),
      state_(state),
      detector_(std::make_unique<perception::TagDetector>(detectorParams(params, layout))),
      tag_tracker_(std::make_unique<perception::TagTracker>(trackerParams(params, layout))),
      screen_(std::make_unique<perception::DetectionScreen>(layout, camera_,
                                                            perception::ScreenParams::from(params.perception.pose))),
      background_(params.perception.background),
      limits_(perception::FrameLimits::forDecimation(params.perception.detector.decimate).withCamera(spec.intrinsics)) {
  if (spec.floor) adoptFloor(*spec.floor);
}

FixedCameraView::~FixedCameraView() = default;

void FixedCameraView::adoptFloor(const perception::FloorCalibration& floor) {
  floor_ = floor;
  T_camera_world_ = floor.T_world_camera.inverse();
  screen_->setCameraPose(floor.T_world_camera);
  estimator_ = std::make_unique<perception::OverheadPoseEstimator>(camera_, layout_, floor, params_.perception.pose);
  // The footprint, the movers and the robot's occlusion of the object are
  // measured as seen from above (the nadir, the tops' planes).
  if (!looks_down_) return;
  state_.setOverheadView(floor.T_world_camera.translation(), layout_.robot.height, layout_.object);
  if (params_.perception.movers.enabled) {
    mover_detector_ = std::make_unique<perception::MoverDetector>(camera_, floor.T_world_camera, params_.perception.movers);
    mover_tracker_ = std::make_unique<perception::MoverTracker>(params_.perception.movers);
    if (background_given_) mover_detector_->setBackground(background_.background());
  }
}

void FixedCameraView::setBackground(const cv::Mat& frame) {
  background_.setBackground(frame);
  background_given_ = true;
  if (mover_detector_) mover_detector_->setBackground(frame);
}

void FixedCameraView::observe(const cv::Mat& frame, double stamp, StageTimes& times) {
  // libapriltag must never see a frame it cannot take (a few rows high
  // crashes it): such a frame is counted and the estimates just age.
  if (const auto why = perception::checkFrame(frame, limits_)) {
    if (refused_++ % 100 == 0) spdlog::warn("{} camera: frame refused ({}): {} so far", name_, *why, refused_);
    return;
  }
  ++frames_;
  const double t0 = monotonicNow();
  // Until the floor is known the whole frame is searched for the anchors;
  // then the tracker looks at full resolution where robot and object are
  // expected (the robot's pose predicted with odometry to this frame's stamp).
  std::vector<perception::TagDetection> detections;
  if (!floor_) {
    detections = detector_->detect(frame);
  } else {
    std::vector<perception::TagPrediction> predictions;
    const perception::PerceptionState ps = state_.state(stamp);
    if (ps.robot.valid) {
      if (auto p = perception::predictMountedTag(layout_.robot, ps.robot.pose, camera_, floor_->T_world_camera))
        predictions.push_back(*p);
    }
    detections = tag_tracker_->track(frame, predictions, screen_.get()).detections;
  }
  const double t1 = monotonicNow();
  if (!floor_) {
    try {
      adoptFloor(perception::estimateFloorFromAnchors(detections, layout_, camera_));
      spdlog::info("{} camera: pose over the floor from {} anchors, reprojection {:.2f} px", name_,
                   floor_->anchor_ids.size(), floor_->reprojection_error_px);
    } catch (const std::exception& e) {
      spdlog::debug("{} camera: no floor yet: {}", name_, e.what());
    }
  }
  if (estimator_) {
    const perception::OverheadObservation obs = estimator_->estimate(detections, stamp);
    if (looks_down_) measureFootprint(frame, obs);
    state_.addObservation(obs);
    updateMovers(frame, stamp);
  }
  addMs(times.detect_ms, 1e3 * (t1 - t0));
  addMs(times.estimate_ms, 1e3 * (monotonicNow() - t1));
}

void FixedCameraView::measureFootprint(const cv::Mat& frame, const perception::OverheadObservation& obs) {
  // The footprint is measured against the background on the first clear
  // views of the object (the median of `footprint.frames` of them, while it
  // still stands where it was put); later frames carry its centre from the tag.
  if (!obs.object_seen || footprint_done_ || !background_.ready()) return;
  perception::RobotSilhouette robot;
  robot.known = obs.robot_seen;
  robot.centre = obs.robot.position();
  robot.radius = params_.robot_radius;
  robot.height = layout_.robot.height;
  const perception::ObjectFootprint fp = perception::estimateObjectFootprint(
      frame, background_, camera_, floor_->T_world_camera, obs.object_tag.tag_centre, obs.object_tag.tag_yaw,
      layout_.object.height, robot, params_.configured_object_radius.value_or(params_.fallback_object_radius),
      params_.perception.footprint);
  if (fp.trustworthy) footprints_.push_back(fp);
  // Done at the first untrusted view (the robot may be close enough to
  // hide part of the object) or once enough views are in.
  footprint_done_ = !fp.trustworthy || static_cast<int>(footprints_.size()) >= params_.perception.footprint.frames;
  const perception::ObjectFootprint best = footprints_.empty() ? fp : perception::medianFootprint(footprints_);
  if (footprint_done_ && best.trustworthy) {
    spdlog::info("object bounding radius {:.3f} m from the image (median of {}, fill {:.2f})", best.radius,
                 footprints_.size(), best.fill);
  } else if (footprint_done_) {
    spdlog::warn("object footprint not trustworthy ({}); using radius {:.3f} m", fp.reason, fp.radius);
  }
  if (!params_.configured_object_radius) state_.setFootprint(best);
}

void FixedCameraView::updateMovers(const cv::Mat& frame, double stamp) {
  if (!mover_detector_) return;
  if (frame.type() != CV_8UC3 || frame.cols != camera_.intrinsics().width || frame.rows != camera_.intrinsics().height)
    return;  // (a grey camera: no colour to tell a person from a shadow)
  // Until robot and object are known their own blobs would be taken for movers.
  const perception::PerceptionState ps = state_.state(stamp);
  if (!ps.robot.valid || !ps.object.valid) return;
  const double object_radius = params_.configured_object_radius.value_or(ps.object_radius);
  const std::vector<perception::KnownBody> known{
      {ps.robot.pose.position(), params_.robot_radius, layout_.robot.height},
      {ps.object.position, object_radius, layout_.object.height}};
  if (!background_given_) mover_detector_->learn(frame, stamp, known);
  mover_tracker_->update(mover_detector_->detect(frame, known), stamp, mover_detector_->cameraCentre());
}

std::vector<MovingObstacle> FixedCameraView::movers() const {
  return mover_tracker_ ? mover_tracker_->movers() : std::vector<MovingObstacle>{};
}

bool FixedCameraView::project(const Eigen::Vector3d& p_world, cv::Point& px) const {
  if (!floor_) return false;
  const Eigen::Vector3d pc = T_camera_world_ * p_world;
  if (pc.z() <= 0.05) return false;
  const auto pts = camera_.project({cv::Point3d(pc.x(), pc.y(), pc.z())});
  px = cv::Point(static_cast<int>(std::lround(pts[0].x)), static_cast<int>(std::lround(pts[0].y)));
  return true;
}

}  // namespace cp::pipeline
