// The perception sections declared once: the tracker's settings are scene
// keys (perception.tracker), the tracker's whole-frame search takes the
// scene's perception.detector, the defaults are the live pipeline's as
// before, unknown keys name the nearest declared one, and every section's
// table in docs/formats.md is the declarations'.
#include <gtest/gtest.h>

#include "error_message.hpp"
#include "formats_table.hpp"
#include "perception/perception_config.hpp"

namespace cp::perception {
namespace {

PerceptionConfig from(const std::string& yaml) {
  return loadPerceptionConfig(YamlReader(YAML::Load(yaml), "scene.yaml", "perception"));
}

TEST(PerceptionParams, TrackerKeysReachTheLiveTracker) {
  const TrackerParams t = liveTrackerParams(
      from("tracker: {full_search_period: 5, roi_margin_px: 24, max_lost_frames: 10}\ndetector: {decimate: 3, blur: 0}\n"));
  EXPECT_EQ(t.full_search_period, 5);
  EXPECT_EQ(t.roi_margin_px, 24.0);
  EXPECT_EQ(t.max_lost_frames, 10);
  EXPECT_EQ(t.fine_search_period, TrackerParams{}.fine_search_period);
  // decimate governs the tracker's whole-frame search, not only the search
  // before the floor is known; the regions of interest stay at full resolution.
  EXPECT_EQ(t.full.decimate, 3.0f);
  EXPECT_EQ(t.full.blur, 0.0f);
  EXPECT_EQ(t.roi.decimate, DetectorParams::live().decimate);
  EXPECT_EQ(t.fine.decimate, DetectorParams::live().decimate);
}

TEST(PerceptionParams, WithoutKeysTheLiveTrackerIsTheOneBefore) {
  const TrackerParams t = liveTrackerParams(from("{}"));
  const TrackerParams live = TrackerParams::live();
  const DetectorParams full = DetectorParams::liveFullFrame();
  EXPECT_EQ(t.full.decimate, full.decimate);
  EXPECT_EQ(t.full.blur, full.blur);
  EXPECT_EQ(t.full.refine_edges, full.refine_edges);
  EXPECT_EQ(t.full.threads, full.threads);
  EXPECT_EQ(t.full.max_bits_corrected, full.max_bits_corrected);
  EXPECT_EQ(t.full_search_period, live.full_search_period);
  EXPECT_EQ(t.fine_search_period, live.fine_search_period);
  EXPECT_EQ(t.roi_scale, live.roi_scale);
  EXPECT_EQ(t.roi_margin_px, live.roi_margin_px);
  EXPECT_EQ(t.default_size_px, live.default_size_px);
  EXPECT_EQ(t.lost_margin_px_per_frame, live.lost_margin_px_per_frame);
  EXPECT_EQ(t.max_lost_margin_px, live.max_lost_margin_px);
  EXPECT_EQ(t.max_lost_frames, live.max_lost_frames);
}

TEST(PerceptionParams, UnknownKeysAndBadValuesNameFileAndKey) {
  std::string e = test::messageOf([] { from("detector: {decimte: 2}\n"); });
  EXPECT_NE(e.find("scene.yaml: perception.detector.decimte: unknown key (did you mean 'decimate'?)"), std::string::npos) << e;
  e = test::messageOf([] { from("tracker: {full_search_period: -1}\n"); });
  EXPECT_NE(e.find("scene.yaml: perception.tracker.full_search_period: must be in [0, 1e+05] frames (got -1)"), std::string::npos) << e;
  e = test::messageOf([] { from("detector: {family: tag36h11}\n"); });
  EXPECT_NE(e.find("perception.detector.family: unknown key"), std::string::npos) << e;
}

TEST(PerceptionParams, EveryDefaultLiesInItsRange) {
  const PerceptionDecls& d = perceptionDecls();
  EXPECT_NO_THROW(checkDeclared(DetectorParams{}, d.detector, "perception.detector"));
  EXPECT_NO_THROW(checkDeclared(PoseEstimatorParams{}, d.pose, "perception.pose"));
  EXPECT_NO_THROW(checkDeclared(FootprintParams{}, d.footprint, "perception.footprint"));
  EXPECT_NO_THROW(checkDeclared(RobotFilterParams{}, d.robot_filter, "perception.robot_filter"));
  EXPECT_NO_THROW(checkDeclared(ObjectTrackerParams{}, d.object_tracker, "perception.object_tracker"));
  EXPECT_NO_THROW(checkDeclared(TrackerParams{}, d.tracker, "perception.tracker"));
}

TEST(PerceptionParams, TheFormatsTablesAreTheDeclarations) {
  for (const std::string section :
       {"detector", "pose", "background", "footprint", "robot_filter", "object_tracker", "onboard", "overhead", "tracker"})
    test::expectFormatsTable("perception." + section, "perceptionParamsMarkdownTable_" + section,
                             perceptionParamsMarkdownTable(section));
}

}  // namespace
}  // namespace cp::perception
