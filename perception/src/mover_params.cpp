#include "perception/mover_params.hpp"

namespace cp::perception {

namespace {

using P = MoverVisionParams;

std::vector<MoverParamDecl> declare() {
  return {
      {"enabled", &P::enabled, 0, 1, "", "false: the overhead camera finds no movers (the distance sensors still do)"},
      {"cell", &P::cell, 0.005, 0.1, "m", "floor raster cell the foreground is sampled on"},
      {"range", &P::range, 0.5, 30, "m", "searched at most this far from the camera's nadir"},
      {"threshold", &P::threshold, 1, 254, "grey", "foreground: a colour channel differs from the background by more"},
      {"shadow_min", &P::shadow_min, 0, 1, "", "a shadow: the background darkened by a ratio of at least this ..."},
      {"shadow_max", &P::shadow_max, 0, 1, "", "... and at most this ..."},
      {"shadow_chroma", &P::shadow_chroma, 0, 1, "", "... the same in every channel within this"},
      {"open_cells", &P::open_cells, 0, 5, "cells", "opening radius against pixel noise"},
      {"mask_margin", &P::mask_margin, 0, 1, "m", "grown around the robot's and the object's silhouettes"},
      {"min_area", &P::min_area, 0, 10, "m^2", "floor a blob must cover to be a mover"},
      {"top_height", &P::top_height, 0.3, 3, "m", "a person's shoulders: their plane when they stand under the camera"},
      {"depth_share", &P::depth_share, 0.2, 1, "", "a person's front-to-back half-depth over their half-width (1: a disc)"},
      {"min_radius", &P::min_radius, 0.02, 2, "m", "smallest disc reported"},
      {"max_radius", &P::max_radius, 0.02, 2, "m", "largest disc reported"},
      {"learn_period", &P::learn_period, 0.01, 600, "s", "without a background image: s per grey level the learned one follows the scene"},
      {"position_sigma", &P::position_sigma, 0.001, 1, "m", "a blob's disc centre, 1-sigma"},
      {"accel_sigma", &P::accel_sigma, 0.01, 50, "m/s^2", "a mover's manoeuvres (constant-velocity filter)"},
      {"gate", &P::gate, 0.05, 5, "m", "a blob farther from a track's prediction starts a track of its own"},
      {"confirm_frames", &P::confirm_frames, 1, 100, "", "frames with its blob before a track is reported"},
      {"drop_after", &P::drop_after, 0.01, 10, "s", "a track without its blob this long is dropped"},
      {"walking_speed", &P::walking_speed, 0, 5, "m/s", "above it a track's heading orients the person's shape"},
  };
}

}  // namespace

const std::vector<MoverParamDecl>& moverParamDecls() {
  static const std::vector<MoverParamDecl> decls = declare();
  return decls;
}

MoverVisionParams loadMoverVisionParams(const YamlReader& section) {
  const MoverVisionParams p = readDeclared(section, moverParamDecls());
  if (p.shadow_min > p.shadow_max) section.fail("shadow_min", "must not exceed shadow_max");
  if (p.min_radius > p.max_radius) section.fail("min_radius", "must not exceed max_radius");
  return p;
}

std::string moverParamsMarkdownTable() { return declaredMarkdownTable(moverParamDecls()); }

}  // namespace cp::perception
