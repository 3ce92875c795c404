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
// Mover ids of fixed camera i start at i times this (a tracker numbers its own from 0).
constexpr int kMoverIdsPerCamera = 100000;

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
}  // namespace

VisionTracker::VisionTracker(const CameraIntrinsics& intrinsics, const perception::TagLayout& layout,
                             std::optional<perception::FloorCalibration> floor, const VisionParams& params)
    : VisionTracker(layout, params, OverheadCameraSpec{intrinsics, std::move(floor)}, std::nullopt) {}

namespace {
std::vector<FixedCameraSpec> overheadOnly(std::optional<OverheadCameraSpec> overhead) {
  std::vector<FixedCameraSpec> fixed;
  if (overhead) {
    FixedCameraSpec f;
    f.intrinsics = overhead->intrinsics;
    f.floor = std::move(overhead->floor);
    fixed.push_back(std::move(f));
  }
  return fixed;
}
}  // namespace

VisionTracker::VisionTracker(const perception::TagLayout& layout, const VisionParams& params,
                             std::optional<OverheadCameraSpec> overhead, std::optional<OnboardCameraSpec> onboard)
    : VisionTracker(layout, params, overheadOnly(std::move(overhead)), std::move(onboard)) {}

VisionTracker::VisionTracker(const perception::TagLayout& layout, const VisionParams& params,
                             std::vector<FixedCameraSpec> fixed, std::optional<OnboardCameraSpec> onboard)
    : layout_(layout), params_(params), state_(estimatorParams(params)) {
  if (fixed.empty() && !onboard) throw InputError("vision: no camera (neither a fixed camera nor one on the robot)");
  for (const FixedCameraSpec& f : fixed) {
    if (fixedCameraIndex(f.name) >= 0) throw InputError("vision: two fixed cameras named '" + f.name + "'");
    fixed_.push_back(std::make_unique<FixedCameraView>(f, layout, params, state_));
  }
  if (onboard) onboard_ = std::make_unique<OnboardView>(*onboard, layout, params.perception);
}

VisionTracker::~VisionTracker() = default;

int VisionTracker::fixedCameraIndex(const std::string& name) const {
  for (std::size_t i = 0; i < fixed_.size(); ++i)
    if (fixed_[i]->name() == name) return static_cast<int>(i);
  return -1;
}

const perception::ScreenCounters& VisionTracker::refusedDetections() const {
  static const perception::ScreenCounters none{};
  return fixed_.empty() ? none : fixed_.front()->screenCounters();
}

int VisionTracker::framesProcessed() const {
  int n = onboard_ ? onboard_->framesProcessed() : 0;
  for (const auto& f : fixed_) n += f->framesProcessed();
  return n;
}

int VisionTracker::framesRefused() const {
  int n = 0;
  for (const auto& f : fixed_) n += f->framesRefused();
  return n;
}

void VisionTracker::setBackground(const cv::Mat& frame) {
  if (!fixed_.empty()) setBackground(0, frame);
}

void VisionTracker::setBackground(std::size_t i, const cv::Mat& frame) {
  FixedCameraView& camera = *fixed_.at(i);
  camera.setBackground(frame);
  for (VisionTracker* s : shadows_)
    if (const int j = s->fixedCameraIndex(camera.name()); j >= 0) s->setBackground(static_cast<std::size_t>(j), frame);
}

void VisionTracker::addOdometry(double stamp, const std::array<double, 7>& o) {
  stamp = onRecordedClock(stamp);
  state_.addOdometry(stamp, Pose2{o[0], o[1], o[2]});
  for (VisionTracker* s : shadows_) s->addOdometry(stamp, o);
}

PerceptionCounts VisionTracker::counts(long source_dropped) const {
  PerceptionCounts c;
  c.frames = framesProcessed();
  c.frames_dropped = source_dropped + framesRefused();
  for (const auto& f : fixed_) {
    const perception::ScreenCounters& s = f->screenCounters();
    c.detections_accepted += s.accepted;
    c.low_margin += s.low_margin;
    c.hamming += s.hamming;
    c.unknown_id += s.unknown_id;
    c.wrong_size += s.wrong_size;
    c.wrong_height += s.wrong_height;
  }
  return c;
}

void VisionTracker::update(const cv::Mat& frame, double stamp, double now, TickState& out) {
  if (fixed_.empty()) updateOnboard(frame, stamp, now, out);
  else updateFixed(0, frame, stamp, now, out);
}

void VisionTracker::updateFixed(std::size_t i, const cv::Mat& frame, double stamp, double now, TickState& out) {
  stamp = onRecordedClock(stamp);
  now = onRecordedClock(now);
  FixedCameraView& camera = *fixed_.at(i);
  camera.observe(frame, stamp, out.times);
  refresh(now, out);
  TickState scratch;
  for (VisionTracker* s : shadows_)
    if (const int j = s->fixedCameraIndex(camera.name()); j >= 0)
      s->updateFixed(static_cast<std::size_t>(j), frame, stamp, now, scratch);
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
  // With several cameras the tick's stage times add up.
  const auto add = [](double& into, double ms) { into = std::isnan(into) ? ms : into + ms; };
  add(out.times.detect_ms, 1e3 * (t1 - t0));
  add(out.times.estimate_ms, 1e3 * (monotonicNow() - t1));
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
  // Every camera that looks down tracks its own; with two, a person both
  // see is two nearby obstacles to the collision monitor (ids kept apart).
  bool tracked = false;
  for (std::size_t i = 0; i < fixed_.size(); ++i) {
    if (!fixed_[i]->findsMovers()) continue;
    if (!tracked) out.movers.movers.clear();
    tracked = true;
    for (MovingObstacle m : fixed_[i]->movers()) {
      m.id += static_cast<int>(i) * kMoverIdsPerCamera;
      out.movers.movers.push_back(m);
    }
  }
}

bool VisionTracker::project(const Vec2& p, double height, const Pose2& robot, cv::Point& px) const {
  if (!isFinite(p)) return false;
  const Eigen::Vector3d world(p.x(), p.y(), height);
  if (fixed_.empty()) return onboard_->project(world, robot, px);
  return fixed_.front()->project(world, px);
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
  std::vector<FixedCameraSpec> fixed;
  for (const CameraSection* c : scene.fixedCameras()) {
    FixedCameraSpec f;
    f.name = c->name;
    f.intrinsics = loadCameraIntrinsics(c->intrinsics);
    f.looks_down = c->looksDown();
    if (c->floor) f.floor = perception::loadFloorCalibration(*c->floor);
    if (c->floor_from_sim) f.floor = perception::FloorCalibration{c->simulatedPose(), 0.0, {}};
    fixed.push_back(std::move(f));
  }
  std::optional<OnboardCameraSpec> onboard;
  if (const CameraSection* c = scene.onboardCamera())
    onboard = OnboardCameraSpec{loadCameraIntrinsics(c->intrinsics), c->robotToOptical()};
  return std::make_unique<VisionTracker>(scene.tags, vp, std::move(fixed), std::move(onboard));
}

}  // namespace cp::pipeline
