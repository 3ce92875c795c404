#pragma once
// Every perception parameter from an optional `perception:` mapping of the
// scene: the sections detector, pose, background, footprint, robot_filter,
// object_tracker, onboard, overhead, tracker and movers, each key optional.
// Each key is declared once (range, unit, description in
// perception_config.cpp and mover_params.cpp; the default is its struct's
// member): the reading (an unknown key refused with the nearest declared
// one, a value outside its range naming file, key and value) and the tables
// of docs/formats.md come from the declarations (a test compares them).
//
// The detector's family comes from `tags.family`, not from here.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"
#include "perception/background_model.hpp"
#include "perception/mover_params.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_tracker.hpp"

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
  /// The live tag tracker's regions of interest and search periods; its
  /// whole-frame search's detector is `detector` (liveTrackerParams).
  TrackerParams tracker;
};

/// The declarations of every section but movers (mover_params.hpp).
struct PerceptionDecls {
  const std::vector<ParamDecl<DetectorParams>>& detector;
  const std::vector<ParamDecl<PoseEstimatorParams>>& pose;
  const std::vector<ParamDecl<BackgroundParams>>& background;
  const std::vector<ParamDecl<FootprintParams>>& footprint;
  const std::vector<ParamDecl<RobotFilterParams>>& robot_filter;
  const std::vector<ParamDecl<ObjectTrackerParams>>& object_tracker;
  const std::vector<ParamDecl<OnboardNoiseParams>>& onboard;
  const std::vector<ParamDecl<OverheadOcclusionParams>>& overhead;
  const std::vector<ParamDecl<TrackerParams>>& tracker;
};
const PerceptionDecls& perceptionDecls();

/// The Markdown table of one section's declarations ("detector", ...,
/// "movers"), as docs/formats.md shows it; throws cp::InputError for a
/// section perception has not.
std::string perceptionParamsMarkdownTable(const std::string& section);

/// The live tag tracker's parameters: the scene's `perception.tracker`, its
/// whole-frame search with the scene's `perception.detector` (so
/// `decimate` governs every decimated search, before the floor is known and
/// after). With no `perception:` keys: TrackerParams::live().
TrackerParams liveTrackerParams(const PerceptionConfig& perception);

/// Reads the mapping (an empty reader gives the defaults). Throws
/// cp::InputError naming file and key for a malformed or out-of-range value.
PerceptionConfig loadPerceptionConfig(const cp::YamlReader& perception);

}  // namespace cp::perception
