#pragma once
// One drawing, two files: opens a PLplot stream per device (pngcairo, svg),
// sets the page, the palette and the fonts, and runs the drawing on each.
// PLplot keeps global state (the current stream), so figures are drawn one
// at a time, whatever thread asks.
#include <plplot/plstream.h>

#include <filesystem>
#include <functional>

#include "plots/figure_files.hpp"

namespace cp::plots::detail {

/// Indices into the palette (PLplot's cmap0) that every figure uses.
enum Ink : PLINT {
  kBackground = 0,
  kBlack,
  kBlue,       // robot
  kOrange,     // object
  kGreen,      // target points
  kRed,        // path
  kPurple,
  kBrown,
  kPink,
  kCyan,
  kGridGrey,   // grid lines
  kUnknownGrey,
  kObstacle,
  kCorridorFill,
  kCorridorEdge,
  kGoalInk,    // goal
  kApproachShade,  // the skill's phases behind time series
  kPushShade,
  kRelocateShade,
  kInkCount
};
// The scene's things, in core's palette (core/palette.hpp).
inline constexpr Ink kRobotInk = kBlue, kObjectInk = kOrange, kTargetInk = kGreen, kPathInk = kRed;

/// Colours of successive series in a panel (time series, activation curves).
Ink seriesInk(std::size_t i);

/// The character height of every figure, in pixels, whatever its page size
/// (the margins are given in character heights, so pages are sized with it).
inline constexpr double kCharPx = 11.0;

/// The factor on PLplot's default text height that gives `relative` times
/// the figures' normal size (for calls that take a scale, like pllegend).
double textScale(double relative);
/// Text (and symbol strings) at `relative` times the figures' normal size.
void setTextSize(plstream& pls, double relative);

struct PageSize {
  int width_px = 1000;
  int height_px = 600;
};

using Drawing = std::function<void(plstream&)>;

/// Draws `draw` into <stem>.png and <stem>.svg. InputError naming the file
/// when it cannot be written (checked before PLplot, which would exit).
FigureFiles writeFigure(const std::filesystem::path& stem, PageSize page, const Drawing& draw);

}  // namespace cp::plots::detail
