// The `perception:` scene mapping, and frames with nothing in them.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "perception/perception_config.hpp"
#include "fixtures/default_scene.hpp"

namespace cp::perception {
namespace {

PerceptionConfig from(const std::string& yaml) {
  return loadPerceptionConfig(YamlReader(YAML::Load(yaml), "scene.yaml", "perception"));
}

TEST(PerceptionConfig, DefaultsAndOverrides) {
  const PerceptionConfig d = loadPerceptionConfig(YamlReader(YAML::Node(YAML::NodeType::Map), "scene.yaml", "perception"));
  EXPECT_FLOAT_EQ(d.detector.blur, DetectorParams{}.blur);
  const PerceptionConfig c = from("detector: {decimate: 1.5, threads: 2}\nrobot_filter: {gate_chi2: 25}\n");
  EXPECT_FLOAT_EQ(c.detector.decimate, 1.5f);
  EXPECT_EQ(c.detector.threads, 2);
  EXPECT_DOUBLE_EQ(c.robot_filter.gate_chi2, 25.0);
  EXPECT_DOUBLE_EQ(c.object_tracker.gate_chi2, ObjectTrackerParams{}.gate_chi2);
}

TEST(PerceptionConfig, BadValuesNameTheKey) {
  const auto expect = [](const std::string& yaml, const std::string& key) {
    try {
      from(yaml);
      FAIL() << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expect("detector: {decimate: 0.2}\n", "perception.detector.decimate");
  expect("detector: {threads: many}\n", "perception.detector.threads");
  expect("footprint: {resolution: 0.5, search_radius: 0.4}\n", "perception.footprint.resolution");
  expect("object_tracker: {fix_sigma: -1}\n", "perception.object_tracker.fix_sigma");
  expect("detector: 3\n", "perception.detector");
}

TEST(EmptyFrames, NothingSeenMeansAStaleStateNotACrash) {
  const TagLayout layout = test::defaultLayout();
  const CameraModel cam(test::defaultCamera(false));
  FloorCalibration floor;
  floor.T_world_camera = test::defaultCameraPose();
  const TagDetector detector(DetectorParams{});
  const cv::Mat blank(720, 1280, CV_8UC3, cv::Scalar(140, 140, 140));
  const auto dets = detector.detect(blank);
  EXPECT_TRUE(dets.empty());
  EXPECT_THROW(estimateFloorFromAnchors(dets, layout, cam), InputError);
  const OverheadObservation obs = OverheadPoseEstimator(cam, layout, floor).estimate(dets, 1.0);
  EXPECT_FALSE(obs.robot_seen);
  EXPECT_FALSE(obs.object_seen);
  StateEstimator est;
  est.addObservation(obs);
  EXPECT_TRUE(est.state(1.0).stale(0.5));
  EXPECT_FALSE(est.state(1.0).robot.valid);
}

}  // namespace
}  // namespace cp::perception
