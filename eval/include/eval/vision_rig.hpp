#pragma once
// The cameras of a `sensing: vision` trial and the tracker that reads them,
// built from the product's own pieces (sim's renderers, pipeline's
// VisionTracker): the overhead camera straight down over the path, the
// camera on the robot, or both fused. The protocol world has no walls, so an
// onboard trial gets its anchors from protocolAnchors() (upright tags on
// thin posts around the path, the same rule for every trial) and its object
// the face tags of objectFaceTags() (sized to each object of the set).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/path.hpp"
#include "core/tag_mount.hpp"
#include "perception/perception_config.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"
#include "pipeline/vision_tracker.hpp"
#include "sim/object_set.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"

namespace cp::eval {

/// Where the protocol world's anchors stand (onboard camera): upright tags
/// facing inwards on the four sides of the path's bounding box grown by
/// `margin` (outside every corridor of the protocol's widths), one every
/// `spacing` metres, their centres `height` above the floor, ids from
/// `first_id` on. The posts themselves are not drawn (decals in free space).
struct ProtocolAnchorParams {
  double margin = 1.5;    ///< m beyond the path's bounding box on each side
  double spacing = 1.0;   ///< m between neighbouring tags along a side (each costs the renderer ~2 ms a frame)
  double size = 0.30;     ///< m, black border (30 px at 4.5 m with the onboard webcam)
  double height = 0.35;   ///< m, tag centre above the floor (the onboard camera sits at 0.30 m)
  int first_id = 100;
};

/// Tags on the object's sides for the camera on the robot: one upright tag
/// centred on each face of the footprint (each polygon edge's part on the
/// outline; four tangent cards around a circle), facing out, as large as the
/// face and the object's height allow (at most `max_size`), its centre at
/// 0.9 height - size / 2. Ids from `first_id` on.
struct ObjectFaceParams {
  double max_size = 0.12;  ///< m (data/scene_onboard.yaml's box faces)
  double min_size = 0.04;  ///< m: a face too small for this gets no tag
  int first_id = 2;
};

/// The cameras of `sensing: vision` trials.
struct VisionTrialSetup {
  /// overhead | onboard | both (eval --camera).
  std::string camera = "overhead";
  // --- the overhead camera: straight down over the middle of the path ---
  std::filesystem::path intrinsics;  ///< camera_info YAML; empty: data/camera_overhead.yaml
  double camera_height = 0.0;        ///< m above the floor; 0: as low as the path's view allows
  /// Robot and object tags (data/scene.yaml's). Overhead: used as they are
  /// (the floor pose is known, anchors unused). Onboard and both: the
  /// anchors and object faces are replaced by the protocol's (above).
  perception::TagLayout tags;
  perception::PerceptionConfig perception;
  // --- the camera on the robot ---
  std::filesystem::path onboard_intrinsics;  ///< camera_info YAML; empty: data/camera_onboard.yaml
  pipeline::OnRobotPose on_robot;            ///< camera.on_robot (embeddedVisionSetup: data/scene_onboard.yaml's)
  /// How the renderers draw (the scene's sim.render: blur, noise, lighting);
  /// its seed is replaced by each trial's.
  sim::RenderParams render;
  // The cameras' timing (latency, the onboard rate) is the scene's, as every
  // mode takes it: pipeline::cameraTiming, passed to makeVisionRig.
  ProtocolAnchorParams anchors;
  ObjectFaceParams faces;
};

/// The embedded scenes' cameras for eval: tags, perception and overhead
/// intrinsics of data/scene.yaml, the onboard camera (intrinsics, on_robot)
/// of data/scene_onboard.yaml. `camera`: overhead | onboard | both; anything
/// else throws cp::InputError naming --camera.
VisionTrialSetup embeddedVisionSetup(const std::string& camera);

/// See ProtocolAnchorParams.
std::vector<perception::AnchorTag> protocolAnchors(const Path& path, const ProtocolAnchorParams& params);

/// See ObjectFaceParams. Poses in the object frame (origin at its
/// bounding-circle centre on the floor).
std::vector<TagMount3d> objectFaceTags(const sim::ObjectSpec& object, const ObjectFaceParams& params);

/// A trial's rendered cameras (either may be null) and its tracker.
struct VisionRig {
  std::unique_ptr<sim::OverheadRenderer> overhead;
  std::unique_ptr<sim::OnboardRenderer> onboard;
  std::unique_ptr<pipeline::VisionTracker> tracker;
  perception::TagLayout tags;  ///< what the renderers draw and the tracker knows
  /// When the frames arrive (the scene's latency per mount, the onboard
  /// rate): what the trial's state source delays and paces them by.
  pipeline::CameraTiming timing;
};

/// The cameras of `setup.camera` for one trial on `path` with `object`
/// (render noise seeded by `seed`), their frames arriving as `timing` says
/// (the scene's: pipeline::cameraTiming).
VisionRig makeVisionRig(const Path& path, const sim::ObjectSpec& object, const VisionTrialSetup& setup,
                        const pipeline::CameraTiming& timing, double robot_radius, std::uint64_t seed);

}  // namespace cp::eval
