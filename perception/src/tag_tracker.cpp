#include "perception/tag_tracker.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "core/errors.hpp"
#include "perception/detection_screen.hpp"

namespace cp::perception {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Smallest crop worth searching: libapriltag needs the tag plus its quiet zone.
constexpr int kMinRoiSide = 12;

// Merges overlapping rectangles until none overlap, so a tag lying in two
// regions is searched (and reported) once.
std::vector<cv::Rect> mergeOverlapping(std::vector<cv::Rect> rects) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < rects.size() && !merged; ++j)
        if ((rects[i] & rects[j]).area() > 0) {
          rects[i] |= rects[j];
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  return rects;
}

// True when `d` is the same tag as one already in `dets` (same id, centres
// closer than half its size).
bool duplicateOf(const TagDetection& d, const std::vector<TagDetection>& dets) {
  const double near = 0.5 * tagSizePx(d);
  for (const TagDetection& o : dets)
    if (o.id == d.id && (o.center - d.center).norm() < near) return true;
  return false;
}

void shift(TagDetection& d, const cv::Point& by) {
  const cp::Vec2 o(by.x, by.y);
  d.center += o;
  for (cp::Vec2& c : d.corners) c += o;
}

}  // namespace

double tagSizePx(const TagDetection& det) {
  double sum = 0.0;
  for (std::size_t k = 0; k < 4; ++k) sum += (det.corners[(k + 1) % 4] - det.corners[k]).norm();
  return 0.25 * sum;
}

TagTracker::TagTracker(const TrackerParams& params)
    : params_(params), roi_detector_(params.roi), full_detector_(params.full), fine_detector_(params.fine) {
  auto nonNegative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InputError(std::string("tracker: ") + name + " must be >= 0 (got " + std::to_string(v) + ")");
  };
  if (params.full_search_period < 0) throw InputError("tracker: full_search_period must be >= 0");
  if (params.fine_search_period < 0) throw InputError("tracker: fine_search_period must be >= 0");
  if (params.max_lost_frames < 0) throw InputError("tracker: max_lost_frames must be >= 0");
  if (!(params.roi_scale > 0.0)) throw InputError("tracker: roi_scale must be > 0");
  if (!(params.default_size_px > 0.0)) throw InputError("tracker: default_size_px must be > 0");
  nonNegative(params.roi_margin_px, "roi_margin_px");
  nonNegative(params.lost_margin_px_per_frame, "lost_margin_px_per_frame");
  nonNegative(params.max_lost_margin_px, "max_lost_margin_px");
  if (params.roi.family != params.full.family || params.roi.family != params.fine.family)
    throw InputError("tracker: roi, full and fine detectors must use one family");
}

TagTracker::~TagTracker() = default;

void TagTracker::reset() {
  tracks_.clear();
  frame_ = 0;
  last_fine_ = -1000000;
}

TrackResult TagTracker::track(const cv::Mat& image, const std::vector<TagPrediction>& predictions,
                              DetectionScreen* screen) {
  const auto t_start = Clock::now();
  TrackResult out;
  if (image.empty()) return out;
  if (image.depth() != CV_8U) throw InputError("tracker: image must be 8-bit");
  const cv::Mat* gray = &image;
  if (image.channels() == 3 || image.channels() == 4) {
    cv::cvtColor(image, gray_, image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
    gray = &gray_;
  } else if (image.channels() != 1) {
    throw InputError("tracker: image must have 1, 3 or 4 channels");
  }
  out.times.convert_ms = msSince(t_start);
  const cv::Rect frame_rect(0, 0, gray->cols, gray->rows);

  // 1. Regions of interest: the caller's predictions first, then the
  // tracker's own tracks for ids without one.
  std::vector<cv::Rect> rects;
  std::set<int> looked_for;
  auto addRegion = [&](const cp::Vec2& centre, double size_px, double extra_margin) {
    const double half = params_.roi_scale * size_px + params_.roi_margin_px + extra_margin;
    const cv::Rect r(static_cast<int>(std::floor(centre.x() - half)), static_cast<int>(std::floor(centre.y() - half)),
                     static_cast<int>(std::ceil(2 * half)) + 1, static_cast<int>(std::ceil(2 * half)) + 1);
    const cv::Rect c = r & frame_rect;
    if (c.width >= kMinRoiSide && c.height >= kMinRoiSide) rects.push_back(c);
  };
  for (const TagPrediction& p : predictions) {
    if (!p.center.allFinite()) continue;
    double size = p.size_px;
    const auto t = tracks_.find(p.id);
    if (!(size > 0.0)) size = t != tracks_.end() ? t->second.size_px : params_.default_size_px;
    addRegion(p.center, size, 0.0);
    looked_for.insert(p.id);
  }
  for (const auto& [id, t] : tracks_) {
    if (looked_for.count(id)) continue;
    const cp::Vec2 centre = t.last.center + t.velocity * (t.lost + 1);
    const double extra = std::min(params_.max_lost_margin_px, params_.lost_margin_px_per_frame * t.lost);
    addRegion(centre, t.size_px, extra);
    looked_for.insert(id);
  }
  rects = mergeOverlapping(std::move(rects));

  const auto t_roi = Clock::now();
  std::vector<TagDetection> found;
  for (const cv::Rect& r : rects) {
    for (TagDetection d : roi_detector_.detect((*gray)(r))) {
      shift(d, r.tl());
      if (!duplicateOf(d, found)) found.push_back(d);
    }
    out.times.roi_pixels += r.area();
  }
  out.times.rois = static_cast<int>(rects.size());
  out.times.roi_ms = msSince(t_roi);

  // The checks run on every new detection as it comes (each step's time is its own).
  auto screenInto = [&](std::vector<TagDetection>& dets) {
    const auto t0 = Clock::now();
    if (screen) {
      std::vector<TagDetection> kept;
      for (const TagDetection& d : dets) {
        std::string reason;
        if (screen->accept(d, reason))
          kept.push_back(d);
        else
          out.rejected.push_back({d, reason});
      }
      dets = std::move(kept);
    }
    out.times.screen_ms += msSince(t0);
  };
  screenInto(found);

  // Which tags should be there and are not.
  auto missingIds = [&]() {
    std::vector<int> missing;
    const std::vector<int>& want =
        params_.expected_ids.empty() ? std::vector<int>(looked_for.begin(), looked_for.end()) : params_.expected_ids;
    for (int id : want) {
      const bool seen = std::any_of(found.begin(), found.end(), [id](const TagDetection& d) { return d.id == id; });
      if (!seen) missing.push_back(id);
    }
    return missing;
  };
  auto addNew = [&](std::vector<TagDetection> dets) {
    std::vector<TagDetection> fresh;
    for (const TagDetection& d : dets)
      if (!duplicateOf(d, found)) fresh.push_back(d);
    screenInto(fresh);
    found.insert(found.end(), fresh.begin(), fresh.end());
  };

  // 2. The decimated whole-frame search: periodically, when an expected tag
  // is missing, or when nothing is tracked at all.
  std::vector<int> missing = missingIds();
  const bool periodic = params_.full_search_period > 0 && frame_ % params_.full_search_period == 0;
  const bool nothing_tracked = looked_for.empty() && params_.expected_ids.empty();
  if (periodic || !missing.empty() || nothing_tracked) {
    const auto t0 = Clock::now();
    addNew(full_detector_.detect(*gray));
    out.times.full_ms = msSince(t0);
    out.times.full_search = true;
    missing = missingIds();
  }
  // 3. The complete search, rate-limited, for expected tags too small for
  // the decimated one.
  const bool fine_due = params_.fine_search_period > 0 && frame_ - last_fine_ >= params_.fine_search_period;
  if (fine_due && (!missing.empty() || (nothing_tracked && found.empty()))) {
    const auto t0 = Clock::now();
    addNew(fine_detector_.detect(*gray));
    out.times.fine_ms = msSince(t0);
    out.times.fine_search = true;
    last_fine_ = frame_;
    missing = missingIds();
  }

  // 4. Tracks: one per id, from the accepted detection nearest to where the
  // tag was expected (a second tag with the same id must not steal the track).
  std::map<int, cp::Vec2> expected_at;
  for (const auto& [id, t] : tracks_) expected_at[id] = t.last.center + t.velocity * (t.lost + 1);
  for (const TagPrediction& p : predictions)
    if (p.center.allFinite()) expected_at[p.id] = p.center;
  std::map<int, const TagDetection*> best;
  for (const TagDetection& d : found) {
    const auto e = expected_at.find(d.id);
    auto score = [&](const TagDetection& x) {
      return e != expected_at.end() ? (x.center - e->second).norm() : -x.decision_margin;
    };
    auto& b = best[d.id];
    if (b == nullptr || score(d) < score(*b)) b = &d;
  }
  const auto& want = params_.expected_ids;
  for (const auto& [id, d] : best) {
    // With a list of expected ids, only those are tracked (others, e.g.
    // anchors once the floor is known, are reported by the whole-frame
    // searches and cost no region every frame).
    if (!want.empty() && std::find(want.begin(), want.end(), id) == want.end() && !expected_at.count(id)) continue;
    auto it = tracks_.find(id);
    if (it == tracks_.end()) {
      Track t;
      t.last = *d;
      t.size_px = tagSizePx(*d);
      tracks_.emplace(id, t);
      continue;
    }
    Track& t = it->second;
    // Velocity only from consecutive sightings; a re-acquired tag starts at rest.
    t.velocity = t.lost == 0 ? cp::Vec2(d->center - t.last.center) : cp::Vec2::Zero();
    t.last = *d;
    t.size_px = tagSizePx(*d);
    t.lost = -1;  // incremented to 0 below
  }
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (++it->second.lost > params_.max_lost_frames)
      it = tracks_.erase(it);
    else
      ++it;
  }

  std::sort(found.begin(), found.end(), [](const TagDetection& a, const TagDetection& b) { return a.id < b.id; });
  out.detections = std::move(found);
  out.missing = std::move(missing);
  ++frame_;
  out.times.total_ms = msSince(t_start);
  return out;
}

}  // namespace cp::perception
