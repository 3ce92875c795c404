#include "perception/perception_config.hpp"

namespace cp::perception {
namespace {

// The ceiling of every "how long without a fix" key (onboard.max_absence,
// overhead.max_occlusion): the skill's own object_lost_timeout ceiling;
// longer, the push would drive on a guess for a minute.
constexpr double kMaxBlind = 60.0;
// Gates in chi-square units: any value above 0.1 is a gate; no upper cap.
constexpr double kBig = 1e9;

std::vector<ParamDecl<DetectorParams>> declareDetector() {
  using P = DetectorParams;
  return {
      {"decimate", &P::decimate, 1, 16, "", "quad search on the image decimated by this factor (1: off); the search before the floor is known and the tracker's whole-frame search"},
      {"blur", &P::blur, -5, 10, "px", "Gaussian blur of the image searched for quads (negative: sharpen; corners are refined on the unblurred image)"},
      {"refine_edges", &P::refine_edges, 0, 1, "", "snap quad edges to strong gradients at full resolution"},
      {"threads", &P::threads, 1, 64, "", "worker threads inside libapriltag"},
      {"max_bits_corrected", &P::max_bits_corrected, 0, 3, "", "bit errors corrected when decoding"},
  };
}

std::vector<ParamDecl<PoseEstimatorParams>> declarePose() {
  using P = PoseEstimatorParams;
  return {
      {"max_hamming", &P::max_hamming, 0, 3, "", "most corrected bit errors accepted in a detection"},
      {"min_decision_margin", &P::min_decision_margin, 0, 1000, "", "smallest libapriltag decision margin accepted"},
      {"max_size_error", &P::max_size_error, 0, 1, "", "largest relative error of a tag's measured edge against its size"},
      {"max_anchor_reprojection_px", &P::max_anchor_reprojection_px, 0, 100, "px", "onboard: largest RMS reprojection error of the anchors for a robot pose"},
  };
}

std::vector<ParamDecl<BackgroundParams>> declareBackground() {
  return {{"threshold", &BackgroundParams::threshold, 1, 254, "grey", "foreground: a colour channel differs from the background by more"}};
}

std::vector<ParamDecl<FootprintParams>> declareFootprint() {
  using P = FootprintParams;
  return {
      {"search_radius", &P::search_radius, 0.02, 3, "m", "largest bounding radius searched around the tag (farther: a leak)"},
      {"resolution", &P::resolution, 1e-4, 0.05, "m", "cell of the top-face raster (below search_radius)"},
      {"open_radius_cells", &P::open_radius_cells, 0, 10, "cells", "opening radius against noise pixels"},
      {"robot_margin", &P::robot_margin, 0, 1, "m", "masked around the robot's silhouette"},
      {"min_fill", &P::min_fill, 0, 1, "", "the region fills at least this share of its bounding circle"},
      {"frames", &P::frames, 1, 60, "", "frames of the still object whose median is the footprint"},
  };
}

std::vector<ParamDecl<RobotFilterParams>> declareRobotFilter() {
  using P = RobotFilterParams;
  return {
      {"odom_noise_per_metre", &P::odom_noise_per_metre, 0, 10, "m/m", "odometry translation noise per metre driven, 1-sigma"},
      {"odom_noise_per_radian", &P::odom_noise_per_radian, 0, 10, "rad/rad", "odometry rotation noise per radian turned"},
      {"odom_yaw_noise_per_metre", &P::odom_yaw_noise_per_metre, 0, 10, "rad/m", "rotation noise from driving"},
      {"odom_noise_position_per_sqrt_s", &P::odom_noise_position_per_sqrt_s, 0, 10, "m/sqrt(s)", "odometry position noise growing with time"},
      {"odom_noise_yaw_per_sqrt_s", &P::odom_noise_yaw_per_sqrt_s, 0, 10, "rad/sqrt(s)", "odometry heading noise growing with time"},
      {"random_walk_position", &P::random_walk_position, 1e-6, 100, "m/sqrt(s)", "without odometry: position random walk"},
      {"random_walk_yaw", &P::random_walk_yaw, 1e-6, 100, "rad/sqrt(s)", "without odometry: heading random walk"},
      {"fix_position_sigma", &P::fix_position_sigma, 1e-6, 10, "m", "a camera fix's position, 1-sigma"},
      {"fix_yaw_sigma", &P::fix_yaw_sigma, 1e-6, 10, "rad", "a camera fix's heading, 1-sigma"},
      {"gate_chi2", &P::gate_chi2, 0.1, kBig, "", "Mahalanobis gate of a fix (3 dof; 16.3: 99.9 %)"},
      {"max_consecutive_rejections", &P::max_consecutive_rejections, 0, 100000, "", "rejected fixes in a row that restart the filter"},
      {"history_seconds", &P::history_seconds, 0.01, 60, "s", "odometry kept for late fixes"},
  };
}

std::vector<ParamDecl<ObjectTrackerParams>> declareObjectTracker() {
  using P = ObjectTrackerParams;
  return {
      {"accel_sigma", &P::accel_sigma, 1e-6, 100, "m/s^2", "how abruptly a pushed object may change speed"},
      {"fix_sigma", &P::fix_sigma, 1e-6, 10, "m", "a camera fix, 1-sigma"},
      {"gate_chi2", &P::gate_chi2, 0.1, kBig, "", "Mahalanobis gate of a fix (2 dof; 13.8: 99.9 %)"},
      {"max_consecutive_rejections", &P::max_consecutive_rejections, 0, 100000, "", "rejected fixes in a row that restart the tracker"},
      {"max_extrapolation", &P::max_extrapolation, 0, 60, "s", "the velocity is extrapolated this long at most, then the object stops"},
      {"initial_velocity_sigma", &P::initial_velocity_sigma, 1e-6, 100, "m/s", "initial velocity uncertainty"},
      {"history_seconds", &P::history_seconds, 0, 60, "s", "accepted fixes kept: a late fix up to this much older is filtered in at its stamp"},
  };
}

std::vector<ParamDecl<OnboardNoiseParams>> declareOnboard() {
  using P = OnboardNoiseParams;
  return {
      {"object_sigma", &P::object_sigma, 1e-6, 10, "m", "the object's centre from a face tag, 1-sigma"},
      {"robot_position_sigma", &P::robot_position_sigma, 1e-6, 10, "m", "the robot's position from the anchors, 1-sigma"},
      {"robot_yaw_sigma", &P::robot_yaw_sigma, 1e-6, 10, "rad", "the robot's heading from the anchors, 1-sigma"},
      {"max_absence", &P::max_absence, 0, kMaxBlind, "s", "the object out of the onboard view this long: its estimate is stale"},
  };
}

std::vector<ParamDecl<OverheadOcclusionParams>> declareOverhead() {
  return {{"max_occlusion", &OverheadOcclusionParams::max_occlusion, 0, kMaxBlind, "s",
           "the object's tag hidden by the robot's body this long is carried by the contact prediction, then stale"}};
}

std::vector<ParamDecl<TrackerParams>> declareTracker() {
  using P = TrackerParams;
  return {
      {"full_search_period", &P::full_search_period, 0, 100000, "frames", "a whole-frame search this often even when every expected tag was found (0: only when one is missing)"},
      {"fine_search_period", &P::fine_search_period, 0, 100000, "frames", "a tag still missing after the decimated search: the whole frame at decimate 1 at most this often (0: never)"},
      {"roi_scale", &P::roi_scale, 1e-3, 100, "", "a region of interest's half side: roi_scale x the tag's size ..."},
      {"roi_margin_px", &P::roi_margin_px, 0, 10000, "px", "... + this, around the predicted centre"},
      {"default_size_px", &P::default_size_px, 1e-3, 10000, "px", "a tag's size assumed before any detection of it"},
      {"lost_margin_px_per_frame", &P::lost_margin_px_per_frame, 0, 10000, "px", "extra margin per frame a tag has been missing ..."},
      {"max_lost_margin_px", &P::max_lost_margin_px, 0, 10000, "px", "... up to this"},
      {"max_lost_frames", &P::max_lost_frames, 0, 100000, "frames", "a tag missing longer loses its region"},
  };
}

/// Each declaration list built once, on first use (one static per function).
template <auto declare>
const auto& once() {
  static const auto decls = declare();
  return decls;
}

}  // namespace

const PerceptionDecls& perceptionDecls() {
  static const PerceptionDecls d{once<declareDetector>(), once<declarePose>(),         once<declareBackground>(),
                                 once<declareFootprint>(), once<declareRobotFilter>(), once<declareObjectTracker>(),
                                 once<declareOnboard>(),   once<declareOverhead>(),    once<declareTracker>()};
  return d;
}

std::string perceptionParamsMarkdownTable(const std::string& section) {
  const PerceptionDecls& d = perceptionDecls();
  if (section == "detector") return declaredMarkdownTable(d.detector);
  if (section == "pose") return declaredMarkdownTable(d.pose);
  if (section == "background") return declaredMarkdownTable(d.background);
  if (section == "footprint") return declaredMarkdownTable(d.footprint);
  if (section == "robot_filter") return declaredMarkdownTable(d.robot_filter);
  if (section == "object_tracker") return declaredMarkdownTable(d.object_tracker);
  if (section == "onboard") return declaredMarkdownTable(d.onboard);
  if (section == "overhead") return declaredMarkdownTable(d.overhead);
  if (section == "tracker") return declaredMarkdownTable(d.tracker);
  if (section == "movers") return moverParamsMarkdownTable();
  throw InputError("perception: no section '" + section + "'");
}

PerceptionConfig loadPerceptionConfig(const YamlReader& p) {
  const PerceptionDecls& d = perceptionDecls();
  PerceptionConfig c;
  const YamlReader detector = p.childOrEmpty("detector");
  c.detector = readDeclared(detector, d.detector);
  c.pose = readDeclared(p.childOrEmpty("pose"), d.pose);
  c.background = readDeclared(p.childOrEmpty("background"), d.background);
  const YamlReader footprint = p.childOrEmpty("footprint");
  c.footprint = readDeclared(footprint, d.footprint);
  if (c.footprint.resolution >= c.footprint.search_radius) footprint.fail("resolution", "must be below search_radius");
  c.robot_filter = readDeclared(p.childOrEmpty("robot_filter"), d.robot_filter);
  c.object_tracker = readDeclared(p.childOrEmpty("object_tracker"), d.object_tracker);
  c.onboard = readDeclared(p.childOrEmpty("onboard"), d.onboard);
  c.overhead = readDeclared(p.childOrEmpty("overhead"), d.overhead);
  c.tracker = readDeclared(p.childOrEmpty("tracker"), d.tracker);
  c.movers = loadMoverVisionParams(p.childOrEmpty("movers"));
  return c;
}

TrackerParams liveTrackerParams(const PerceptionConfig& c) {
  TrackerParams t = c.tracker;
  t.full = c.detector;
  return t;
}

}  // namespace cp::perception
