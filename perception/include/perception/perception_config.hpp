#pragma once
// Every perception parameter from an optional `perception:` mapping of the
// scene, each key optional with the documented default of its struct:
//
//   perception:
//     detector:   {decimate: 2.0, blur: 0.8, refine_edges: true, threads: 1, max_bits_corrected: 2}
//     pose:       {max_hamming: 1, min_decision_margin: 15, max_size_error: 0.15, max_anchor_reprojection_px: 3}
//     background: {threshold: 28}
//     footprint:  {search_radius: 0.6, resolution: 0.004, open_radius_cells: 1, robot_margin: 0.02, min_fill: 0.12, frames: 5}
//     robot_filter: {fix_position_sigma: 0.005, fix_yaw_sigma: 0.01, gate_chi2: 16.3, history_seconds: 1.5, ...}
//     object_tracker: {accel_sigma: 0.8, fix_sigma: 0.005, gate_chi2: 13.8, max_extrapolation: 0.5, ...}
//     onboard: {object_sigma: 0.004, robot_position_sigma: 0.01, robot_yaw_sigma: 0.01, max_absence: 4.0}
//     overhead: {max_occlusion: 15.0}
//     movers: {cell: 0.02, mask_margin: 0.08, confirm_frames: 3, ...}  (mover_params.hpp)
//
// The detector's family comes from `tags.family`, not from here.
#include "core/config.hpp"
#include "perception/background_model.hpp"
#include "perception/mover_params.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/tag_detector.hpp"

namespace cp::perception {

struct PerceptionConfig {
  DetectorParams detector;
  PoseEstimatorParams pose;
  BackgroundParams background;
  FootprintParams footprint;
  RobotFilterParams robot_filter;
  ObjectTrackerParams object_tracker;
  OnboardNoiseParams onboard;  ///< a camera on the robot
  OverheadOcclusionParams overhead;  ///< the overhead camera's view hidden by the robot
  MoverVisionParams movers;  ///< people and other untagged movers in the overhead camera
};

/// Reads the mapping (an empty reader gives the defaults). Throws
/// cp::InputError naming file and key for a malformed or out-of-range value.
PerceptionConfig loadPerceptionConfig(const cp::YamlReader& perception);

}  // namespace cp::perception
