#include "perception/perception_config.hpp"

#include <cmath>
#include <sstream>

namespace cp::perception {
namespace {

// Reads an optional number and checks lo <= v <= hi.
template <typename T>
void read(const YamlReader& r, const std::string& key, T& v, double lo, double hi) {
  v = r.get<T>(key, v);
  const double d = static_cast<double>(v);
  if (!std::isfinite(d) || d < lo || d > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "] (got " << d << ")";
    r.fail(key, os.str());
  }
}

}  // namespace

PerceptionConfig loadPerceptionConfig(const YamlReader& p) {
  PerceptionConfig c;
  const double big = 1e9;
  {
    const YamlReader r = p.childOrEmpty("detector");
    read(r, "decimate", c.detector.decimate, 1.0, 16.0);
    read(r, "blur", c.detector.blur, -5.0, 10.0);
    c.detector.refine_edges = r.get<bool>("refine_edges", c.detector.refine_edges);
    read(r, "threads", c.detector.threads, 1, 64);
    read(r, "max_bits_corrected", c.detector.max_bits_corrected, 0, 3);
  }
  {
    const YamlReader r = p.childOrEmpty("pose");
    read(r, "max_hamming", c.pose.max_hamming, 0, 3);
    read(r, "min_decision_margin", c.pose.min_decision_margin, 0.0, 1000.0);
    read(r, "max_size_error", c.pose.max_size_error, 0.0, 1.0);
    read(r, "max_anchor_reprojection_px", c.pose.max_anchor_reprojection_px, 0.0, 100.0);
  }
  read(p.childOrEmpty("background"), "threshold", c.background.threshold, 1, 254);
  {
    const YamlReader r = p.childOrEmpty("footprint");
    read(r, "search_radius", c.footprint.search_radius, 0.02, 3.0);
    read(r, "resolution", c.footprint.resolution, 1e-4, 0.05);
    read(r, "open_radius_cells", c.footprint.open_radius_cells, 0, 10);
    read(r, "robot_margin", c.footprint.robot_margin, 0.0, 1.0);
    read(r, "min_fill", c.footprint.min_fill, 0.0, 1.0);
    read(r, "frames", c.footprint.frames, 1, 60);
    if (c.footprint.resolution >= c.footprint.search_radius) r.fail("resolution", "must be below search_radius");
  }
  {
    const YamlReader r = p.childOrEmpty("robot_filter");
    auto& f = c.robot_filter;
    read(r, "odom_noise_per_metre", f.odom_noise_per_metre, 0.0, 10.0);
    read(r, "odom_noise_per_radian", f.odom_noise_per_radian, 0.0, 10.0);
    read(r, "odom_yaw_noise_per_metre", f.odom_yaw_noise_per_metre, 0.0, 10.0);
    read(r, "odom_noise_position_per_sqrt_s", f.odom_noise_position_per_sqrt_s, 0.0, 10.0);
    read(r, "odom_noise_yaw_per_sqrt_s", f.odom_noise_yaw_per_sqrt_s, 0.0, 10.0);
    read(r, "random_walk_position", f.random_walk_position, 1e-6, 100.0);
    read(r, "random_walk_yaw", f.random_walk_yaw, 1e-6, 100.0);
    read(r, "fix_position_sigma", f.fix_position_sigma, 1e-6, 10.0);
    read(r, "fix_yaw_sigma", f.fix_yaw_sigma, 1e-6, 10.0);
    read(r, "gate_chi2", f.gate_chi2, 0.1, big);
    read(r, "max_consecutive_rejections", f.max_consecutive_rejections, 0, 100000);
    read(r, "history_seconds", f.history_seconds, 0.01, 60.0);
  }
  {
    const YamlReader r = p.childOrEmpty("object_tracker");
    auto& t = c.object_tracker;
    read(r, "accel_sigma", t.accel_sigma, 1e-6, 100.0);
    read(r, "fix_sigma", t.fix_sigma, 1e-6, 10.0);
    read(r, "gate_chi2", t.gate_chi2, 0.1, big);
    read(r, "max_consecutive_rejections", t.max_consecutive_rejections, 0, 100000);
    read(r, "max_extrapolation", t.max_extrapolation, 0.0, 60.0);
    read(r, "initial_velocity_sigma", t.initial_velocity_sigma, 1e-6, 100.0);
    read(r, "history_seconds", t.history_seconds, 0.0, 60.0);
  }
  {
    const YamlReader r = p.childOrEmpty("onboard");
    auto& o = c.onboard;
    read(r, "object_sigma", o.object_sigma, 1e-6, 10.0);
    read(r, "robot_position_sigma", o.robot_position_sigma, 1e-6, 10.0);
    read(r, "robot_yaw_sigma", o.robot_yaw_sigma, 1e-6, 10.0);
    // Up to the skill's own object_lost_timeout ceiling: longer, the push
    // would drive on a guess for a minute.
    read(r, "max_absence", o.max_absence, 0.0, 60.0);
  }
  // The same ceiling: a push hidden behind the robot for longer drives on a guess.
  read(p.childOrEmpty("overhead"), "max_occlusion", c.overhead.max_occlusion, 0.0, 60.0);
  c.movers = loadMoverVisionParams(p.childOrEmpty("movers"));
  return c;
}

}  // namespace cp::perception
