// Detection + pose per frame at 1280x720 and 1920x1080 on rendered scenes of
// the default room (robot, object, four anchors), side by side with
//  (a) the bare libapriltag call at the same settings, and
//  (b) OpenCV ArUco's DICT_APRILTAG_36h11 detector (default parameters),
// on the same gray frames, one core. Prints medians, the ratios and the
// detection counts after the Google Benchmark table.
//
//   build-perception/bench/perception/perception_bench
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <benchmark/benchmark.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "fixtures/default_scene.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/tag_detector.hpp"

namespace {
using namespace cp::perception;

struct Resolution {
  int width, height;
};

struct Frames {
  std::vector<cv::Mat> gray;
  cp::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_world_camera;
};

// Four placements of robot and object in the room, rendered once per size.
const Frames& framesFor(int width) {
  static std::map<int, Frames> cache;
  auto it = cache.find(width);
  if (it != cache.end()) return it->second;
  Frames f;
  const double scale = width / 1280.0;
  f.intrinsics = test::defaultCamera(false);
  f.intrinsics.width = width;
  f.intrinsics.height = static_cast<int>(720 * scale);
  for (int i : {0, 2, 4, 5}) f.intrinsics.K[static_cast<std::size_t>(i)] *= scale;
  f.T_world_camera = test::defaultCameraPose();
  const TagLayout layout = test::defaultLayout();
  const TagFamilyHandle fam(layout.family);
  const std::vector<cp::Pose2> robots = {{1.5, 2.0, 0.3}, {4.6, 1.2, 2.5}, {3.0, 3.8, -1.9}, {0.9, 3.9, -0.8}};
  const std::vector<cp::Pose2> objects = {{2.4, 2.2, -0.4}, {3.8, 3.6, 1.2}, {1.2, 1.0, 3.0}, {5.0, 2.5, 0.1}};
  for (std::size_t k = 0; k < robots.size(); ++k) {
    test::ScenePlacement p;
    p.robot = robots[k];
    p.object = objects[k];
    p.object_body = {{-0.15, -0.1}, {0.15, -0.1}, {0.15, 0.1}, {-0.15, 0.1}};
    cv::Mat bgr = test::renderScene(test::makeScene(layout, f.intrinsics, f.T_world_camera, p, 20 + k), fam);
    cv::Mat gray;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    f.gray.push_back(gray);
  }
  return cache.emplace(width, std::move(f)).first->second;
}

const Resolution kSizes[] = {{1280, 720}, {1920, 1080}};

// range(1) = blur sigma in tenths of a pixel (the same for every contender
// that has the setting): 0 = DetectorParams' default, 8 = 0.8 px, which on a
// noisy sensor keeps libapriltag's quad search from chasing noise.
DetectorParams paramsFor(const benchmark::State& state) {
  DetectorParams p;
  p.blur = static_cast<float>(state.range(1)) / 10.0f;
  return p;
}

void BM_Pipeline(benchmark::State& state) {
  const Frames& fr = framesFor(static_cast<int>(state.range(0)));
  const TagDetector detector(paramsFor(state));
  FloorCalibration floor;
  floor.T_world_camera = fr.T_world_camera;
  const OverheadPoseEstimator est(CameraModel(fr.intrinsics), test::defaultLayout(), floor);
  std::size_t i = 0, dets = 0, frames = 0;
  for (auto _ : state) {
    const cv::Mat& img = fr.gray[i++ % fr.gray.size()];
    const auto d = detector.detect(img);
    const OverheadObservation obs = est.estimate(d, 0.0);
    benchmark::DoNotOptimize(obs.robot.x);
    dets += d.size();
    ++frames;
  }
  state.counters["detections_per_frame"] = static_cast<double>(dets) / std::max<std::size_t>(frames, 1);
}

void BM_BareApriltag(benchmark::State& state) {
  const Frames& fr = framesFor(static_cast<int>(state.range(0)));
  apriltag_family_t* fam = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family_bits(td, fam, 2);
  const DetectorParams defaults = paramsFor(state);
  td->quad_decimate = defaults.decimate;
  td->quad_sigma = defaults.blur;
  td->refine_edges = defaults.refine_edges;
  td->nthreads = defaults.threads;
  std::size_t i = 0, dets = 0, frames = 0;
  for (auto _ : state) {
    const cv::Mat& img = fr.gray[i++ % fr.gray.size()];
    image_u8_t im{img.cols, img.rows, static_cast<int32_t>(img.step[0]), const_cast<uint8_t*>(img.ptr<uint8_t>())};
    zarray_t* z = apriltag_detector_detect(td, &im);
    dets += static_cast<std::size_t>(zarray_size(z));
    ++frames;
    apriltag_detections_destroy(z);
  }
  state.counters["detections_per_frame"] = static_cast<double>(dets) / std::max<std::size_t>(frames, 1);
  apriltag_detector_destroy(td);
  tag36h11_destroy(fam);
}

void BM_OpenCvAruco(benchmark::State& state) {
  const Frames& fr = framesFor(static_cast<int>(state.range(0)));
  if (state.range(1) != 0) {
    state.SkipWithError("ArUco has no blur setting (run once, blur 0)");
    return;
  }
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  std::size_t i = 0, dets = 0, frames = 0;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  for (auto _ : state) {
    const cv::Mat& img = fr.gray[i++ % fr.gray.size()];
    cv::aruco::detectMarkers(img, dict, corners, ids, params);
    dets += ids.size();
    ++frames;
  }
  state.counters["detections_per_frame"] = static_cast<double>(dets) / std::max<std::size_t>(frames, 1);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const int blur_tenths : {0, 8})
    for (const auto& s : kSizes) b->Args({s.width, blur_tenths});
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.3);
}

BENCHMARK(BM_Pipeline)->Apply(sizes);
BENCHMARK(BM_BareApriltag)->Apply(sizes);
BENCHMARK(BM_OpenCvAruco)->Apply(sizes);

// Collects the medians so the ratios can be printed after the table.
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.aggregate_name == "median") {
        medians[r.run_name.function_name][r.run_name.args] = r.GetAdjustedRealTime();
        cpu[r.run_name.function_name][r.run_name.args] = r.GetAdjustedCPUTime();
        const auto c = r.counters.find("detections_per_frame");
        if (c != r.counters.end()) counts[r.run_name.function_name][r.run_name.args] = c->second.value;
      }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, std::map<std::string, double>> medians, cpu, counts;
};

}  // namespace

int main(int argc, char** argv) {
  // On one core: the pipeline's libapriltag runs single-threaded (DetectorParams default).
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  MedianCollector rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  // On a shared machine wall time includes waiting for a core; CPU time is
  // the work done. Both are medians over the repetitions.
  for (const char* kind : {"wall", "cpu"}) {
    auto& m = std::string(kind) == "wall" ? rep.medians : rep.cpu;
    std::printf("\nmedian %s ms per frame (detections per frame; ratio to bare libapriltag)\n", kind);
    std::printf("%-19s %-28s %-20s %-28s\n", "size", "pipeline (detect+pose)", "bare libapriltag", "OpenCV ArUco 36h11");
    for (const char* blur : {"0", "8"})
      for (const auto& s : kSizes) {
        const std::string arg = std::to_string(s.width) + "/" + blur;
        const std::string aruco_arg = std::to_string(s.width) + "/0";
        const double p = m["BM_Pipeline"][arg], a = m["BM_BareApriltag"][arg], o = m["BM_OpenCvAruco"][aruco_arg];
        if (a <= 0) continue;
        std::printf("%4dx%-5d blur %.1f %7.2f (%.1f; x%.3f)%4s %7.2f (%.1f)%7s %7.2f (%.1f; x%.2f)\n", s.width,
                    s.height, std::atof(blur) / 10, p, rep.counts["BM_Pipeline"][arg], p / a, "", a,
                    rep.counts["BM_BareApriltag"][arg], "", o, rep.counts["BM_OpenCvAruco"][aruco_arg], o / a);
      }
  }
  benchmark::Shutdown();
  return 0;
}
