#include "perception/tag_detector.hpp"

#include <apriltag/apriltag.h>

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "core/errors.hpp"
#include "perception/tag_family.hpp"

namespace cp::perception {

struct TagDetector::Impl {
  TagFamilyHandle family;
  apriltag_detector_t* detector = nullptr;
  // Reused between calls so a steady video does not allocate per frame.
  mutable cv::Mat gray;
};

DetectorParams DetectorParams::stillImage() {
  DetectorParams p;
  p.decimate = 1.0f;
  p.blur = 0.0f;
  p.refine_edges = true;
  return p;
}

DetectorParams DetectorParams::live() { return stillImage(); }

DetectorParams DetectorParams::liveFullFrame() { return DetectorParams{}; }

const std::vector<std::string>& supportedTagFamilies() { return tagFamilyNames(); }

TagDetector::TagDetector(const DetectorParams& params) : params_(params), impl_(std::make_unique<Impl>()) {
  if (!(params.decimate >= 1.0f) || !std::isfinite(params.decimate))
    throw InputError("detector: decimate must be >= 1 (got " + std::to_string(params.decimate) + ")");
  if (!std::isfinite(params.blur)) throw InputError("detector: blur must be finite");
  if (params.threads < 1) throw InputError("detector: threads must be >= 1 (got " + std::to_string(params.threads) + ")");
  if (params.max_bits_corrected < 0 || params.max_bits_corrected > 3)
    throw InputError("detector: max_bits_corrected must be 0..3 (got " +
                     std::to_string(params.max_bits_corrected) + ")");
  impl_->family = TagFamilyHandle(params.family);  // throws InputError naming an unknown family
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family.get(), params.max_bits_corrected);
  impl_->detector->quad_decimate = params.decimate;
  impl_->detector->quad_sigma = params.blur;
  impl_->detector->refine_edges = params.refine_edges;
  impl_->detector->nthreads = params.threads;
}

TagDetector::~TagDetector() {
  if (impl_ && impl_->detector) apriltag_detector_destroy(impl_->detector);
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& image) const {
  std::vector<TagDetection> out;
  if (image.empty()) return out;
  if (image.depth() != CV_8U) throw InputError("detector: image must be 8-bit (got depth " + std::to_string(image.depth()) + ")");
  const cv::Mat* gray = &image;
  if (image.channels() == 3) {
    cv::cvtColor(image, impl_->gray, cv::COLOR_BGR2GRAY);
    gray = &impl_->gray;
  } else if (image.channels() == 4) {
    cv::cvtColor(image, impl_->gray, cv::COLOR_BGRA2GRAY);
    gray = &impl_->gray;
  } else if (image.channels() != 1) {
    throw InputError("detector: image must have 1, 3 or 4 channels (got " + std::to_string(image.channels()) + ")");
  }
  // libapriltag reads the buffer only; it takes a non-const pointer.
  image_u8_t im{gray->cols, gray->rows, static_cast<int32_t>(gray->step[0]), const_cast<uint8_t*>(gray->ptr<uint8_t>())};
  zarray_t* dets = apriltag_detector_detect(impl_->detector, &im);
  const int n = zarray_size(dets);
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(dets, i, &d);
    TagDetection t;
    t.id = d->id;
    t.family = params_.family;
    t.hamming = d->hamming;
    t.decision_margin = d->decision_margin;
    t.center = {d->c[0], d->c[1]};
    for (int k = 0; k < 4; ++k) t.corners[static_cast<std::size_t>(k)] = {d->p[k][0], d->p[k][1]};
    out.push_back(t);
  }
  apriltag_detections_destroy(dets);
  return out;
}

}  // namespace cp::perception
