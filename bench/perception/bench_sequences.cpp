// Detection on sequences, not single frames: rendered pushes (the robot
// driving a box on a curve) at 1280x720 and 1920x1080 through a cheap IP
// camera (sim::CameraEffects::cheapIpCamera(): JPEG 70, 1/60 s motion blur,
// photon noise, uneven light), robot tag 0.16 m and object tag 0.10 m from
// 3 m. Side by side on the same frames in one run, one core:
//   tracker      perception::TagTracker (ROIs at decimate 1, whole frame at 2 now and then)
//   bare d1      libapriltag's own defaults at decimate 1 (quad_sigma 0, refine_edges)
//   bare d2      the same at decimate 2
//   bare d2 s.8  decimate 2 with the 0.8 px quad blur of DetectorParams::liveFullFrame()
//   aruco        OpenCV ArUco, DICT_APRILTAG_36h11, default parameters
// Per contender: median and mean ms per frame (wall, steady_clock around the
// call on the gray frame), recall of each tag (id right, centre within
// max(2 px, 15 % of its size)), and the time ratio to bare d2 and bare d1.
//
//   build/bench/perception/perception_sequence_bench [frames]   (default 60)
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "perception/tag_tracker.hpp"
#include "fixtures/push_sequence.hpp"

namespace {
using namespace cp::perception;
using Clock = std::chrono::steady_clock;

struct Outcome {
  std::string name;
  std::vector<double> ms;
  int hits[2] = {0, 0};
  double median() const {
    std::vector<double> v = ms;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
  double mean() const {
    double s = 0;
    for (double x : v()) s += x;
    return s / static_cast<double>(ms.size());
  }
  const std::vector<double>& v() const { return ms; }
};

using DetectFn = std::function<std::vector<TagDetection>(const cv::Mat& gray)>;

Outcome runOn(const std::string& name, const std::vector<cv::Mat>& gray, const test::PushSequence& seq,
              const DetectFn& detect) {
  Outcome o;
  o.name = name;
  for (std::size_t k = 0; k < gray.size(); ++k) {
    const auto t0 = Clock::now();
    const std::vector<TagDetection> dets = detect(gray[k]);
    o.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    for (int t = 0; t < 2; ++t) o.hits[t] += test::found(dets, seq.truth[k][static_cast<std::size_t>(t)]) ? 1 : 0;
  }
  return o;
}

DetectFn bareApriltag(float decimate, float sigma) {
  auto fam = std::shared_ptr<apriltag_family_t>(tag36h11_create(), tag36h11_destroy);
  auto td = std::shared_ptr<apriltag_detector_t>(apriltag_detector_create(), apriltag_detector_destroy);
  apriltag_detector_add_family_bits(td.get(), fam.get(), 2);
  td->quad_decimate = decimate;
  td->quad_sigma = sigma;
  td->refine_edges = true;
  td->nthreads = 1;
  return [fam, td](const cv::Mat& img) {
    image_u8_t im{img.cols, img.rows, static_cast<int32_t>(img.step[0]), const_cast<uint8_t*>(img.ptr<uint8_t>())};
    zarray_t* z = apriltag_detector_detect(td.get(), &im);
    std::vector<TagDetection> out;
    for (int i = 0; i < zarray_size(z); ++i) {
      apriltag_detection_t* d = nullptr;
      zarray_get(z, i, &d);
      TagDetection t;
      t.id = d->id;
      t.center = {d->c[0], d->c[1]};
      out.push_back(t);
    }
    apriltag_detections_destroy(z);
    return out;
  };
}

DetectFn aruco() {
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  return [dict, params](const cv::Mat& img) {
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(img, dict, corners, ids, params);
    std::vector<TagDetection> out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      TagDetection t;
      t.id = ids[i];
      cv::Point2f c(0, 0);
      for (const auto& p : corners[i]) c += p * 0.25f;
      t.center = {c.x + kApriltagPixelOffset, c.y + kApriltagPixelOffset};  // OpenCV -> libapriltag pixels
      out.push_back(t);
    }
    return out;
  };
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  const int frames = argc > 1 ? std::max(5, std::atoi(argv[1])) : 60;
  for (const int width : {1280, 1920}) {
    test::PushSequenceParams p;
    p.width = width;
    p.frames = frames;
    p.effects = cp::sim::CameraEffects::cheapIpCamera();
    const test::PushSequence seq = test::renderPushSequence(p);
    std::vector<cv::Mat> gray(seq.frames.size());
    for (std::size_t k = 0; k < gray.size(); ++k) cv::cvtColor(seq.frames[k], gray[k], cv::COLOR_BGR2GRAY);

    TrackerParams tp = TrackerParams::live();
    tp.expected_ids = {seq.layout.robot.id, seq.layout.object.id};
    TagTracker tracker(tp);
    std::vector<Outcome> out;
    out.push_back(runOn("tracker", gray, seq, [&](const cv::Mat& g) { return tracker.track(g).detections; }));
    out.push_back(runOn("bare d1", gray, seq, bareApriltag(1.0f, 0.0f)));
    out.push_back(runOn("bare d2", gray, seq, bareApriltag(2.0f, 0.0f)));
    out.push_back(runOn("bare d2 s.8", gray, seq, bareApriltag(2.0f, 0.8f)));
    out.push_back(runOn("aruco", gray, seq, aruco()));

    const double d1 = out[1].median(), d2 = out[2].median();
    std::printf("\n%dx%d, %d frames, cheap IP camera (JPEG 70, 1/60 s blur); robot tag %.0f px, object tag %.0f px\n",
                width, seq.intrinsics.height, frames, seq.truth[0][0].size_px, seq.truth[0][1].size_px);
    std::printf("%-12s %10s %10s %8s %8s %10s %10s\n", "contender", "median ms", "mean ms", "x bare d2", "x bare d1",
                "recall rob", "recall obj");
    for (const Outcome& o : out)
      std::printf("%-12s %10.2f %10.2f %8.3f %8.3f %10.3f %10.3f\n", o.name.c_str(), o.median(), o.mean(),
                  o.median() / d2, o.median() / d1, o.hits[0] / static_cast<double>(frames),
                  o.hits[1] / static_cast<double>(frames));
  }
  return 0;
}
