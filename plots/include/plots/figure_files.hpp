#pragma once
// Every figure is written twice from one drawing: a PNG to look at and an
// SVG beside it to scale or edit. A figure function takes a file stem
// ("out/signals") and returns the two files it wrote.
#include <filesystem>

namespace cp::plots {

struct FigureFiles {
  std::filesystem::path png;  ///< <stem>.png (PLplot's pngcairo device)
  std::filesystem::path svg;  ///< <stem>.svg (PLplot's svg device: text stays text)
};

/// "out/signals" (or "out/signals.png") -> out/signals.png, out/signals.svg.
FigureFiles figureFiles(const std::filesystem::path& stem);

}  // namespace cp::plots
