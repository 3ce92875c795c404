#include "calib/intrinsics.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"

namespace cp::calib {

double viewRmsError(const BoardView& view, const cv::Mat& K, const cv::Mat& D, const cv::Mat& rvec,
                    const cv::Mat& tvec) {
  std::vector<cv::Point2f> projected;
  cv::projectPoints(view.object_points, rvec, tvec, K, D, projected);
  double sum = 0.0;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f d = projected[i] - view.image_points[i];
    sum += static_cast<double>(d.dot(d));
  }
  return projected.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(projected.size()));
}

namespace {

struct Fit {
  cv::Mat K, D;
  std::vector<double> errors;  // per used view
  double rms = 0.0;
};

Fit fit(const std::vector<const BoardView*>& used, cv::Size size, const IntrinsicsParams& params) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const BoardView* v : used) {
    object.push_back(v->object_points);
    image.push_back(v->image_points);
  }
  Fit f;
  f.K = cv::Mat::eye(3, 3, CV_64F);
  f.D = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  int flags = 0;
  if (!params.estimate_k3) flags |= cv::CALIB_FIX_K3;
  try {
    f.rms = cv::calibrateCamera(object, image, size, f.K, f.D, rvecs, tvecs, flags,
                                cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  } catch (const cv::Exception& e) {
    // OpenCV refuses degenerate input (e.g. every view fronto-parallel and collinear).
    throw InputError(std::string("calibration failed on these views: ") + e.err +
                     " (views need the board at several tilts)");
  }
  for (std::size_t i = 0; i < used.size(); ++i) f.errors.push_back(viewRmsError(*used[i], f.K, f.D, rvecs[i], tvecs[i]));
  return f;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

bool finiteMat(const cv::Mat& m) { return cv::checkRange(m); }

}  // namespace

IntrinsicsResult calibrateIntrinsics(const std::vector<BoardView>& views, cv::Size image_size,
                                     const IntrinsicsParams& params, const std::string& camera_name) {
  if (static_cast<int>(views.size()) < params.min_views)
    throw InputError("too few board views: " + std::to_string(views.size()) + " usable, at least " +
                     std::to_string(params.min_views) + " needed (move the board over the whole image, at " +
                     "several distances and tilts)");
  if (image_size.width <= 0 || image_size.height <= 0) throw InputError("calibration: unknown image size");
  for (const auto& v : views)
    if (v.image_points.size() < 4 || v.image_points.size() != v.object_points.size())
      throw InputError(v.source + ": a board view needs at least 4 matched corners");

  std::vector<bool> rejected(views.size(), false);
  const int max_rejections = static_cast<int>(params.max_rejected_fraction * static_cast<double>(views.size()));
  int n_rejected = 0;
  Fit best;
  std::vector<const BoardView*> used;
  for (;;) {
    used.clear();
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < views.size(); ++i)
      if (!rejected[i]) {
        used.push_back(&views[i]);
        index.push_back(i);
      }
    best = fit(used, image_size, params);
    // Reject the single worst view and refit: one bad view inflates the errors
    // of the others, so rejecting several at once would throw good views away.
    const auto worst = static_cast<std::size_t>(std::max_element(best.errors.begin(), best.errors.end()) -
                                                best.errors.begin());
    const double worst_error = best.errors[worst];
    const bool is_outlier =
        worst_error > params.reject_factor * median(best.errors) && worst_error > params.reject_floor_px;
    const bool may_reject = n_rejected < max_rejections && static_cast<int>(used.size()) > params.min_views;
    if (!is_outlier || !may_reject) break;
    rejected[index[worst]] = true;
    ++n_rejected;
  }

  IntrinsicsResult r;
  r.rms_px = best.rms;
  r.used_views = static_cast<int>(used.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    ViewReport rep{views[i].source, 0.0, rejected[i]};
    if (!rejected[i]) rep.rms_px = best.errors[k++];
    r.views.push_back(rep);
  }
  CoverageGrid grid(image_size, params.coverage);
  for (const BoardView* v : used) grid.add(*v);
  r.coverage = grid.fraction();

  r.camera.width = image_size.width;
  r.camera.height = image_size.height;
  r.camera.name = camera_name;
  for (int i = 0; i < 9; ++i) r.camera.K[static_cast<std::size_t>(i)] = best.K.at<double>(i / 3, i % 3);
  r.camera.distortion_model = "plumb_bob";
  r.camera.D.assign(5, 0.0);
  for (int i = 0; i < std::min(5, static_cast<int>(best.D.total())); ++i)
    r.camera.D[static_cast<std::size_t>(i)] = best.D.at<double>(i);

  char buf[200];
  if (r.used_views < params.recommended_views) {
    std::snprintf(buf, sizeof buf, "only %d views used (%d or more recommended)", r.used_views,
                  params.recommended_views);
    r.warnings.emplace_back(buf);
  }
  if (r.coverage < params.min_coverage) {
    std::snprintf(buf, sizeof buf,
                  "the views cover %.0f%% of the image (%.0f%% recommended): distortion near the "
                  "uncovered edges is extrapolated",
                  100.0 * r.coverage, 100.0 * params.min_coverage);
    r.warnings.emplace_back(buf);
  }
  if (!finiteMat(best.K) || !finiteMat(best.D) || !std::isfinite(best.rms)) {
    r.refusal = "the calibration diverged (non-finite parameters): the views are degenerate";
  } else if (best.rms > params.max_rms_px) {
    std::snprintf(buf, sizeof buf,
                  "RMS reprojection error %.3f px exceeds the limit of %.3f px (--max-rms): blurred or "
                  "bent board, or a wrong --square/--board",
                  best.rms, params.max_rms_px);
    r.refusal = buf;
  } else if (!(r.camera.fx() > 0.0) || !(r.camera.fy() > 0.0)) {
    r.refusal = "the calibration produced a non-positive focal length";
  }
  return r;
}

}  // namespace cp::calib
