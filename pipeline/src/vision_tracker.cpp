#include "pipeline/vision_tracker.hpp"

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "pipeline/overlay_colours.hpp"
#include "pipeline/recording.hpp"

namespace cp::pipeline {

namespace {
perception::StateEstimatorParams estimatorParams(const VisionParams& p) {
  perception::StateEstimatorParams e;
  e.robot = p.perception.robot_filter;
  e.object = p.perception.object_tracker;
  e.onboard = p.perception.onboard;
  e.configured_object_radius = p.configured_object_radius.value_or(p.fallback_object_radius);
  e.robot_radius = p.robot_radius;
  e.overhead = p.perception.overhead;
  // A camera on the robot loses the object whenever the robot turns away
  // or comes close, the overhead camera a low object behind the robot's
  // body: past a few frames, the contact geometry predicts it.
  e.contact_prediction_after = 0.2;
  return e;
}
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
}  // namespace

VisionTracker::VisionTracker(const CameraIntrinsics& intrinsics, const perception::TagLayout& layout,
                             std::optional<perception::FloorCalibration> floor, const VisionParams& params)
    : VisionTracker(layout, params, OverheadCameraSpec{intrinsics, std::move(floor)}, std::nullopt) {}

VisionTracker::VisionTracker(const perception::TagLayout& layout, const VisionParams& params,
                             std::optional<OverheadCameraSpec> overhead, std::optional<OnboardCameraSpec> onboard)
    : layout_(layout), background_(params.perception.background), params_(params), state_(estimatorParams(params)) {
  if (!overhead && !onboard) throw InputError("vision: no camera (neither overhead nor onboard)");
  if (overhead) {
    camera_.emplace(overhead->intrinsics);
    detector_ = std::make_unique<perception::TagDetector>(detectorParams(params, layout));
    tag_tracker_ = std::make_unique<perception::TagTracker>(trackerParams(params, layout));
    screen_ = std::make_unique<perception::DetectionScreen>(layout, *camera_,
                                                            perception::ScreenParams::from(params.perception.pose));
    limits_ = perception::FrameLimits::forDecimation(params.perception.detector.decimate).withCamera(overhead->intrinsics);
    if (overhead->floor) adoptFloor(*overhead->floor);
  }
  if (onboard) onboard_ = std::make_unique<OnboardView>(*onboard, layout, params.perception);
}

VisionTracker::~VisionTracker() = default;

const perception::ScreenCounters& VisionTracker::refusedDetections() const {
  static const perception::ScreenCounters none{};
  return screen_ ? screen_->counters() : none;
}

void VisionTracker::adoptFloor(const perception::FloorCalibration& floor) {
  floor_ = floor;
  T_camera_world_ = floor.T_world_camera.inverse();
  screen_->setCameraPose(floor.T_world_camera);
  estimator_ = std::make_unique<perception::OverheadPoseEstimator>(*camera_, layout_, floor, params_.perception.pose);
  state_.setOverheadView(floor.T_world_camera.translation(), layout_.robot.height, layout_.object);
  if (params_.perception.movers.enabled) {
    mover_detector_ = std::make_unique<perception::MoverDetector>(*camera_, floor.T_world_camera, params_.perception.movers);
    mover_tracker_ = std::make_unique<perception::MoverTracker>(params_.perception.movers);
    if (background_given_) mover_detector_->setBackground(background_.background());
  }
}

void VisionTracker::setBackground(const cv::Mat& frame) {
  background_.setBackground(frame);
  background_given_ = true;
  if (mover_detector_) mover_detector_->setBackground(frame);
  for (VisionTracker* s : shadows_)
    if (s->hasOverhead()) s->setBackground(frame);
}

void VisionTracker::addOdometry(double stamp, const std::array<double, 7>& o) {
  stamp = onRecordedClock(stamp);
  state_.addOdometry(stamp, Pose2{o[0], o[1], o[2]});
  for (VisionTracker* s : shadows_) s->addOdometry(stamp, o);
}

PerceptionCounts VisionTracker::counts(long source_dropped) const {
  const perception::ScreenCounters& s = refusedDetections();
  PerceptionCounts c;
  c.frames = framesProcessed();
  c.frames_dropped = source_dropped + refused_;
  c.detections_accepted = s.accepted;
  c.low_margin = s.low_margin;
  c.hamming = s.hamming;
  c.unknown_id = s.unknown_id;
  c.wrong_size = s.wrong_size;
  c.wrong_height = s.wrong_height;
  return c;
}

void VisionTracker::update(const cv::Mat& frame, double stamp, double now, TickState& out) {
  stamp = onRecordedClock(stamp);
  now = onRecordedClock(now);
  if (!camera_) {
    updateOnboard(frame, stamp, now, out);
    return;
  }
  updateOverhead(frame, stamp, now, out);
  TickState scratch;
  for (VisionTracker* s : shadows_)
    if (s->hasOverhead()) s->update(frame, stamp, now, scratch);
}

void VisionTracker::updateOnboard(const cv::Mat& frame, double stamp, double now, TickState& out) {
  stamp = onRecordedClock(stamp);
  now = onRecordedClock(now);
  TickState scratch;
  for (VisionTracker* s : shadows_)
    if (s->hasOnboard()) s->updateOnboard(frame, stamp, now, scratch);
  const double t0 = monotonicNow();
  const std::optional<perception::OnboardObservation> obs = onboard_->observe(frame, stamp);
  const double t1 = monotonicNow();
  if (obs) state_.addObservation(*obs);
  refresh(now, out);
  // With both cameras the tick's stage times add up.
  const auto add = [](double& into, double ms) { into = std::isnan(into) ? ms : into + ms; };
  add(out.times.detect_ms, 1e3 * (t1 - t0));
  add(out.times.estimate_ms, 1e3 * (monotonicNow() - t1));
}

void VisionTracker::updateOverhead(const cv::Mat& frame, double stamp, double now, TickState& out) {
  // libapriltag must never see a frame it cannot take (a few rows high
  // crashes it): such a frame is counted and the estimates just age.
  if (const auto why = perception::checkFrame(frame, limits_)) {
    if (refused_++ % 100 == 0) spdlog::warn("frame refused ({}): {} so far", *why, refused_);
    refresh(now, out);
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
      if (auto p = perception::predictMountedTag(layout_.robot, ps.robot.pose, *camera_, floor_->T_world_camera))
        predictions.push_back(*p);
    }
    detections = tag_tracker_->track(frame, predictions, screen_.get()).detections;
  }
  const double t1 = monotonicNow();
  if (!floor_) {
    try {
      adoptFloor(perception::estimateFloorFromAnchors(detections, layout_, *camera_));
      spdlog::info("camera pose over the floor from {} anchors, reprojection {:.2f} px", floor_->anchor_ids.size(),
                   floor_->reprojection_error_px);
    } catch (const std::exception& e) {
      spdlog::debug("no floor yet: {}", e.what());
    }
  }
  if (estimator_) {
    const perception::OverheadObservation obs = estimator_->estimate(detections, stamp);
    // The footprint is measured against the background on the first clear
    // views of the object (the median of `footprint.frames` of them, while it
    // still stands where it was put); later frames carry its centre from the tag.
    if (obs.object_seen && !footprint_done_ && background_.ready()) {
      perception::RobotSilhouette robot;
      robot.known = obs.robot_seen;
      robot.centre = obs.robot.position();
      robot.radius = params_.robot_radius;
      robot.height = layout_.robot.height;
      const perception::ObjectFootprint fp = perception::estimateObjectFootprint(
          frame, background_, *camera_, floor_->T_world_camera, obs.object_tag.tag_centre, obs.object_tag.tag_yaw,
          layout_.object.height, robot, params_.configured_object_radius.value_or(params_.fallback_object_radius),
          params_.perception.footprint);
      if (fp.trustworthy) footprints_.push_back(fp);
      // Done at the first untrusted view (the robot may be close enough to
      // hide part of the object) or once enough views are in.
      footprint_done_ = !fp.trustworthy ||
                        static_cast<int>(footprints_.size()) >= params_.perception.footprint.frames;
      const perception::ObjectFootprint best = footprints_.empty() ? fp : perception::medianFootprint(footprints_);
      if (footprint_done_ && best.trustworthy) {
        spdlog::info("object bounding radius {:.3f} m from the image (median of {}, fill {:.2f})", best.radius,
                     footprints_.size(), best.fill);
      } else if (footprint_done_) {
        spdlog::warn("object footprint not trustworthy ({}); using radius {:.3f} m", fp.reason, fp.radius);
      }
      if (!params_.configured_object_radius) state_.setFootprint(best);
    }
    state_.addObservation(obs);
    updateMovers(frame, stamp);
  }
  refresh(now, out);
  out.times.detect_ms = 1e3 * (t1 - t0);
  out.times.estimate_ms = 1e3 * (monotonicNow() - t1);
}

void VisionTracker::updateMovers(const cv::Mat& frame, double stamp) {
  if (!mover_detector_) return;
  if (frame.type() != CV_8UC3 || frame.cols != camera_->intrinsics().width || frame.rows != camera_->intrinsics().height)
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

void VisionTracker::refresh(double now, TickState& out) const {
  now = onRecordedClock(now);
  const perception::PerceptionState ps = state_.state(now);
  out.robot_ok = ps.robot.valid;
  out.robot = ps.robot.pose;
  out.robot_age = ps.robot.valid ? ps.robot.age() : 1e9;
  out.object_ok = ps.object.valid;
  out.object = ps.object.position;
  out.object_age = ps.object.valid ? ps.object.age : 1e9;
  // The camera on the robot loses the object while the robot relocates
  // around it, the overhead camera a low object the robot's body hides:
  // that absence is expected, and the estimate (predicted from the last fix
  // and the contact) is trusted for max_absence, resp. max_occlusion. An
  // object missing where the overhead camera should see it gets none.
  double allowance = onboard_ ? params_.perception.onboard.max_absence : 0.0;
  if (ps.object_hidden_by_robot) allowance = std::max(allowance, params_.perception.overhead.max_occlusion);
  out.object_absence_allowance = allowance;
  out.object_radius = params_.configured_object_radius.value_or(ps.object_radius);
  // The object's yaw from its tag (its body frame is the tag's), with the
  // age of that tag's last fix.
  out.object_yaw = ps.object_yaw;
  out.object_yaw_age = std::isfinite(ps.object_yaw) ? ps.object_yaw_age : 1e9;
  // Each stamped with its frame's capture time: the collision monitor
  // predicts it from there.
  if (mover_tracker_) out.movers.movers = mover_tracker_->movers();
}

bool VisionTracker::project(const Vec2& p, double height, const Pose2& robot, cv::Point& px) const {
  if (!isFinite(p)) return false;
  if (!camera_) return onboard_->project(Eigen::Vector3d(p.x(), p.y(), height), robot, px);
  if (!floor_) return false;
  const Eigen::Vector3d pc = T_camera_world_ * Eigen::Vector3d(p.x(), p.y(), height);
  if (pc.z() <= 0.05) return false;
  const auto pts = camera_->project({cv::Point3d(pc.x(), pc.y(), pc.z())});
  px = cv::Point(static_cast<int>(std::lround(pts[0].x)), static_cast<int>(std::lround(pts[0].y)));
  return true;
}

void VisionTracker::drawOverlay(cv::Mat& frame, const Corridor* corridor, const TickState& st,
                                const control::SkillOutput* out) const {
  auto polyline = [&](const std::vector<Vec2>& pts, double h, const cv::Scalar& colour, int thick) {
    std::vector<cv::Point> px;
    for (const Vec2& p : pts) {
      cv::Point q;
      if (project(p, h, st.robot, q)) px.push_back(q);
    }
    if (px.size() >= 2) cv::polylines(frame, px, false, colour, thick, cv::LINE_AA);
  };
  auto circle = [&](const Vec2& c, double r, double h, const cv::Scalar& colour) {
    std::vector<Vec2> ring;
    for (int k = 0; k <= 36; ++k) ring.push_back(c + r * Vec2(std::cos(k * kPi / 18), std::sin(k * kPi / 18)));
    polyline(ring, h, colour, 2);
  };
  if (corridor) {
    const Path& path = corridor->path();
    std::vector<Vec2> left, right;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Vec2 tan = path.tangentAt(path.arcLength(i));
      const Vec2 n(-tan.y(), tan.x());
      left.push_back(path[i] + 0.5 * corridor->widthAt(i) * n);
      right.push_back(path[i] - 0.5 * corridor->widthAt(i) * n);
    }
    polyline(left, 0.0, bgr(palette::kCorridorEdge), 2);
    polyline(right, 0.0, bgr(palette::kCorridorEdge), 2);
    polyline(path.points(), 0.0, bgr(palette::kPath), 2);
  }
  if (st.robot_ok) circle(st.robot.position(), params_.robot_radius, layout_.robot.height, bgr(palette::kRobot));
  if (st.object_ok) circle(st.object, st.object_radius, layout_.object.height, bgr(palette::kObject));
  if (out && isFinite(out->target)) {
    cv::Point q;
    if (project(out->target, 0.0, st.robot, q)) cv::circle(frame, q, 7, bgr(palette::kTarget), cv::FILLED, cv::LINE_AA);
    auto arrow = [&](const Vec2& v, const cv::Scalar& colour) {
      if (!isFinite(v) || !st.robot_ok) return;
      cv::Point a, b;
      if (project(st.robot.position(), layout_.robot.height, st.robot, a) &&
          project(st.robot.position() + 0.4 * v, layout_.robot.height, st.robot, b))
        cv::arrowedLine(frame, a, b, colour, 2, cv::LINE_AA, 0, 0.25);
    };
    arrow(out->v_push, bgr(palette::kTarget));
    arrow(out->v_relocate, bgr(kRelocateArrow));
  }
  char text[200];
  if (out) {
    std::snprintf(text, sizeof text, "t %.1f s  %s  psi_push %.2f  V %.3f m/s  mu_gamma %.2f", st.t,
                  control::toString(out->state), out->psi_push, out->speed, out->mu_gamma);
  } else {
    std::snprintf(text, sizeof text, "t %.1f s  waiting for robot and object", st.t);
  }
  cv::rectangle(frame, {0, 0}, {frame.cols, 30}, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(frame, text, {10, 21}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  if (out && !out->reason.empty()) {
    cv::putText(frame, out->reason, {10, frame.rows - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 255), 2,
                cv::LINE_AA);
  }
}

std::unique_ptr<VisionTracker> makeVisionTracker(const Scene& scene) {
  VisionParams vp;
  vp.perception = scene.perception;
  vp.robot_radius = scene.robot_radius;
  vp.configured_object_radius = scene.object_radius;
  std::optional<OverheadCameraSpec> overhead;
  if (const CameraSection* c = scene.overheadCamera()) {
    overhead.emplace();
    overhead->intrinsics = loadCameraIntrinsics(c->intrinsics);
    if (c->floor) overhead->floor = perception::loadFloorCalibration(*c->floor);
  }
  std::optional<OnboardCameraSpec> onboard;
  if (const CameraSection* c = scene.onboardCamera())
    onboard = OnboardCameraSpec{loadCameraIntrinsics(c->intrinsics), c->robotToOptical()};
  return std::make_unique<VisionTracker>(scene.tags, vp, std::move(overhead), std::move(onboard));
}

}  // namespace cp::pipeline
