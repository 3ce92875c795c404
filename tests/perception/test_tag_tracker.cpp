// TagTracker on rendered pushes with a real camera's artefacts (JPEG, motion
// blur, photon noise, uneven light): recall, recovery after an occlusion, and
// the false-positive checks of DetectionScreen.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cstdio>

#include "perception/detection_screen.hpp"
#include "perception/tag_prediction.hpp"
#include "perception/tag_tracker.hpp"
#include "fixtures/push_sequence.hpp"

namespace cp::perception {
namespace {

// JPEG quality 60 and a 1/30 s exposure at 0.35 m/s: ~2 px of motion blur.
test::PushSequenceParams harshCamera(int frames) {
  test::PushSequenceParams p;
  p.frames = frames;
  p.effects = sim::CameraEffects::cheapIpCamera();
  p.effects.jpeg_quality = 60;
  p.effects.exposure_time = 1.0 / 30.0;
  return p;
}

TrackerParams trackerFor(const TagLayout& layout) {
  TrackerParams tp = TrackerParams::live();
  tp.expected_ids = {layout.robot.id, layout.object.id};
  return tp;
}

TEST(TagTracker, RecallOnJpeg60MotionBlurredPush) {
  const test::PushSequence seq = test::renderPushSequence(harshCamera(90));
  TagTracker tracker(trackerFor(seq.layout));
  int hits[2] = {0, 0}, full = 0, fine = 0;
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const TrackResult r = tracker.track(seq.frames[k]);
    for (int t = 0; t < 2; ++t) hits[t] += test::found(r.detections, seq.truth[k][static_cast<std::size_t>(t)]) ? 1 : 0;
    full += r.times.full_search ? 1 : 0;
    fine += r.times.fine_search ? 1 : 0;
  }
  const double n = static_cast<double>(seq.frames.size());
  std::printf("recall robot %.3f object %.3f (object tag %.1f px); %d decimated and %d fine whole-frame searches in %zu frames\n",
              hits[0] / n, hits[1] / n, seq.truth[0][1].size_px, full, fine, seq.frames.size());
  EXPECT_GE(hits[0] / n, 0.99);
  EXPECT_GE(hits[1] / n, 0.99);
  // Tracking, not searching: whole-frame searches are the exception.
  EXPECT_LE(full, static_cast<int>(n / 10));
}

TEST(TagTracker, RecoversWithinTwoFramesAfterFullOcclusion) {
  const test::PushSequence seq = test::renderPushSequence(harshCamera(45));
  TagTracker tracker(trackerFor(seq.layout));
  constexpr std::size_t kFrom = 15, kTo = 27;  // object tag hidden in [kFrom, kTo)
  int reported_while_hidden = 0;
  long recovered_at = -1;
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    cv::Mat img = seq.frames[k].clone();
    const test::TagTruth& obj = seq.truth[k][1];
    if (k >= kFrom && k < kTo) {
      // Something (an arm, the robot's body) covers the whole tag and its ring.
      const double h = 0.9 * obj.size_px;
      cv::rectangle(img, cv::Point2d(obj.center.x() - h, obj.center.y() - h),
                    cv::Point2d(obj.center.x() + h, obj.center.y() + h), cv::Scalar(90, 120, 160), cv::FILLED);
    }
    const TrackResult r = tracker.track(img);
    const bool seen = test::found(r.detections, obj);
    if (k >= kFrom && k < kTo) {
      reported_while_hidden += std::any_of(r.detections.begin(), r.detections.end(),
                                           [](const TagDetection& d) { return d.id == 1; });
      EXPECT_NE(std::find(r.missing.begin(), r.missing.end(), 1), r.missing.end()) << "frame " << k;
    } else if (k >= kTo && seen && recovered_at < 0) {
      recovered_at = static_cast<long>(k);
    }
    // The robot's tag is tracked throughout.
    EXPECT_TRUE(test::found(r.detections, seq.truth[k][0])) << "frame " << k;
  }
  EXPECT_EQ(reported_while_hidden, 0);
  ASSERT_GE(recovered_at, 0) << "never recovered";
  // Within 2 frames: the first or the second visible frame.
  EXPECT_LE(recovered_at - static_cast<long>(kTo), 1);
}

TEST(TagTracker, FollowsExternalPredictions) {
  // The caller's predictions (the state estimator's) place the regions; with
  // exact ones every frame is served by them, never by a whole-frame search.
  const test::PushSequence seq = test::renderPushSequence(harshCamera(20));
  TrackerParams tp = trackerFor(seq.layout);
  tp.full_search_period = 0;
  TagTracker tracker(tp);
  const CameraModel cam(seq.intrinsics);
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    std::vector<TagPrediction> preds;
    for (const auto& t : seq.truth[k]) preds.push_back({t.id, t.center, t.size_px});
    const TrackResult r = tracker.track(seq.frames[k], preds);
    EXPECT_FALSE(r.times.full_search) << "frame " << k;
    // Robot and object touch: their regions may be merged into one.
    EXPECT_GE(r.times.rois, 1);
    EXPECT_LE(r.times.rois, 2);
    for (const auto& t : seq.truth[k]) EXPECT_TRUE(test::found(r.detections, t)) << "frame " << k << " id " << t.id;
  }
  // predictMountedTag agrees with the renderer's projection.
  const auto p = predictMountedTag(seq.layout.robot, {1.4, 2.2, 0.2}, cam, seq.T_world_camera);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->size_px, 448.0 * 0.16 / 2.7, 1.5);
}

TEST(DetectionScreen, RejectsFalseTagsAndCountsThem) {
  // A copy of the robot's tag (id 0) at the wrong size on the floor and a tag
  // the layout does not know (id 7), both plainly visible.
  test::PushSequenceParams p = harshCamera(6);
  p.extra_floor_tags = {{0, 0.12, 3.6, 1.6, 0.3}, {7, 0.16, 4.2, 3.0, 0.0}};
  const test::PushSequence seq = test::renderPushSequence(p);
  DetectionScreen screen(seq.layout, CameraModel(seq.intrinsics));
  screen.setCameraPose(seq.T_world_camera);
  TagTracker tracker(trackerFor(seq.layout));
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const TrackResult r = tracker.track(seq.frames[k], {}, &screen);
    // The real robot tag is kept; no accepted id 0 away from the robot.
    int robot_tags = 0;
    for (const TagDetection& d : r.detections) {
      EXPECT_NE(d.id, 7) << "frame " << k;
      if (d.id == 0) {
        ++robot_tags;
        EXPECT_TRUE(test::found({d}, seq.truth[k][0])) << "frame " << k;
        EXPECT_NEAR(screen.impliedHeight(d), 0.30, 0.05);
      }
    }
    EXPECT_EQ(robot_tags, 1) << "frame " << k;
  }
  const ScreenCounters& c = screen.counters();
  std::printf("screen: %ld accepted, %ld wrong size, %ld unknown id, %ld low margin, %ld hamming\n", c.accepted,
              c.wrong_size, c.unknown_id, c.low_margin, c.hamming);
  // Both false tags are seen by the first whole-frame search and rejected;
  // later searches (periodic) see them again.
  EXPECT_GE(c.wrong_size, 1);
  EXPECT_GE(c.unknown_id, 1);
}

TEST(DetectionScreen, ImpliedHeightOfAFloorCopy) {
  // A copy of the robot's tag at its nominal size lying on the floor: seen on
  // the robot's plane (z = 0.30) from 3 m it is only 10 % small, inside
  // max_size_error, but it implies height 0, not 0.30.
  test::PushSequenceParams p = harshCamera(1);
  p.extra_floor_tags = {{0, 0.16, 3.6, 1.6, 0.3}};
  const test::PushSequence seq = test::renderPushSequence(p);
  DetectionScreen screen(seq.layout, CameraModel(seq.intrinsics));
  screen.setCameraPose(seq.T_world_camera);
  const TagDetector det(DetectorParams::stillImage());
  int floor_copies = 0, genuine = 0;
  for (const TagDetection& d : det.detect(seq.frames[0])) {
    if (d.id != 0) continue;
    std::string reason;
    if (test::found({d}, seq.truth[0][0])) {
      ++genuine;
      EXPECT_TRUE(screen.accept(d, reason)) << reason;
      continue;
    }
    ++floor_copies;
    EXPECT_NEAR(screen.impliedHeight(d), 0.0, 0.05);
    EXPECT_NEAR(screen.sizeError(d), -0.30 / 3.0, 0.03);  // (3 - 0.3) / 3 - 1
    EXPECT_FALSE(screen.accept(d, reason));
    EXPECT_EQ(reason, "wrong_height");
  }
  EXPECT_EQ(floor_copies, 1);
  EXPECT_EQ(genuine, 1);
  EXPECT_EQ(screen.counters().wrong_height, 1);
}

TEST(TagTracker, RejectsBadParams) {
  TrackerParams tp;
  tp.roi_scale = 0.0;
  EXPECT_THROW(TagTracker{tp}, InputError);
  tp = TrackerParams{};
  tp.full_search_period = -1;
  EXPECT_THROW(TagTracker{tp}, InputError);
}

}  // namespace
}  // namespace cp::perception
