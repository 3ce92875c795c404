#pragma once
// One colour per thing of the scene, the same in the operator's console
// (served to the page in /api/scene), the figures (plots' PLplot palette)
// and the overlay drawn on the camera frames (overlay.mp4, the console's
// video). Chosen to read on the figures' white and the console's dark
// background alike (Tableau 10 hues, colour-blind safe).
#include <cstdint>
#include <cstdio>
#include <string>

namespace cp::palette {

struct Rgb {
  std::uint8_t r, g, b;
};

inline constexpr Rgb kRobot{31, 119, 180};         ///< blue: the robot's disc, track and command
inline constexpr Rgb kObject{255, 127, 14};        ///< orange: the object's disc and track
inline constexpr Rgb kGoal{148, 103, 189};         ///< purple: the goal
inline constexpr Rgb kPath{214, 39, 40};           ///< red: the planned path
inline constexpr Rgb kCorridorEdge{220, 165, 0};   ///< amber: the corridor's edges
inline constexpr Rgb kCorridorFill{255, 238, 150}; ///< light amber: the corridor's area (figures)
inline constexpr Rgb kTarget{44, 160, 44};         ///< green: the target point T and the push direction

/// "#rrggbb", the way CSS and SVG write it.
inline std::string hex(Rgb c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

}  // namespace cp::palette
