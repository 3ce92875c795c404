#pragma once
// The parameters of seeing movers without tags in the overhead camera
// (mover_detector.hpp, mover_tracker.hpp), each declared once (key, default,
// range, unit, description in mover_params.cpp): the defaults of
// MoverVisionParams, the scene's `perception.movers:` section with its
// ranges, and the table in docs/formats.md all come from it.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"

namespace cp::perception {

struct MoverVisionParams {
  bool enabled = true;
  // Segmentation, on a floor raster (mover_detector.hpp).
  double cell = 0.02;            ///< m, raster cell on the floor
  double range = 6.0;            ///< m from the camera's nadir that is searched at most
  double threshold = 28;         ///< grey levels a colour channel must differ from the background by
  double shadow_min = 0.45;      ///< a shadow darkens the background by a uniform ratio in [shadow_min, shadow_max]
  double shadow_max = 0.92;
  double shadow_chroma = 0.08;   ///< channels of a shadow agree on that ratio within this
  double open_cells = 1;         ///< opening radius (cells) against noise
  double mask_margin = 0.08;     ///< m grown around the robot's and the object's silhouettes (edges, blur, shadows)
  double min_area = 0.03;        ///< m^2 of floor a blob must cover
  double top_height = 1.45;      ///< m, a person's shoulders: the plane used when they stand under the camera
  double depth_share = 0.55;     ///< a person's front-to-back half-depth over their half-width (1: a disc)
  double min_radius = 0.10;      ///< m, discs are kept within [min_radius, max_radius]
  double max_radius = 0.60;
  double learn_period = 1.0;     ///< s per grey level a learned background follows the scene (no background given)
  // Tracking (mover_tracker.hpp).
  double position_sigma = 0.04;  ///< m, a blob's disc centre, 1-sigma
  double accel_sigma = 2.0;      ///< m/s^2, a walking person's manoeuvres
  double gate = 0.6;             ///< m, a blob farther than this from a track's prediction starts another
  double confirm_frames = 3;     ///< a track is reported after this many frames with its blob
  double drop_after = 0.5;       ///< s without its blob and a track is dropped
  double walking_speed = 0.25;   ///< m/s, above it a track's heading orients the person's shape
};

using MoverParamDecl = ParamDecl<MoverVisionParams>;

/// Every declaration, in the order of docs/formats.md's table.
const std::vector<MoverParamDecl>& moverParamDecls();

/// Reads `perception.movers:` (an empty reader: the defaults). Throws
/// cp::InputError naming the file, the key and the value when a number lies
/// outside its declared range or the pairs disagree (min above max).
MoverVisionParams loadMoverVisionParams(const YamlReader& section);

/// The Markdown table of every declaration (docs/formats.md).
std::string moverParamsMarkdownTable();

}  // namespace cp::perception
