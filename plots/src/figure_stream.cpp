#include "figure_stream.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <mutex>

#include "core/errors.hpp"
#include "core/palette.hpp"

namespace cp::plots {

FigureFiles figureFiles(const std::filesystem::path& stem) {
  std::filesystem::path base = stem;
  if (base.extension() == ".png" || base.extension() == ".svg") base.replace_extension();
  FigureFiles f;
  f.png = base;
  f.png += ".png";
  f.svg = base;
  f.svg += ".svg";
  return f;
}

namespace detail {
namespace {

// PLplot scales its default text with the page (by its mean side), so that
// a wide figure would get large letters; this factor brings the character
// height back to kCharPx on every page. Set per stream, under the mutex.
double g_text_scale = 1.0;


struct Rgb {
  PLINT r, g, b;
};

// The scene's colours come from core's palette, shared with the console and
// the camera overlay.
constexpr Rgb rgb(palette::Rgb c) { return {c.r, c.g, c.b}; }

// Colour-blind-safe hues (Tableau 10) for data, greys and yellow for the scene.
constexpr std::array<Rgb, kInkCount> kPalette{{
    {255, 255, 255},  // background
    {0, 0, 0},        // black
    rgb(palette::kRobot),   // blue: robot
    rgb(palette::kObject),  // orange: object
    rgb(palette::kTarget),  // green: target points
    rgb(palette::kPath),    // red: path
    {148, 103, 189},  // purple (series; the goal's hue too)
    {140, 86, 75},    // brown
    {227, 119, 194},  // pink
    {23, 190, 207},   // cyan
    {225, 225, 225},  // grid grey
    {190, 190, 190},  // unknown grey
    {70, 70, 70},     // obstacle
    rgb(palette::kCorridorFill),
    rgb(palette::kCorridorEdge),
    rgb(palette::kGoal),  // the goal
    {222, 235, 247},      // approach phase (light blue)
    {229, 245, 224},      // push phase (light green)
    {254, 230, 206},      // relocate phase (light orange)
}};

std::mutex& plplotMutex() {
  static std::mutex m;
  return m;
}

// PLplot ends the process on an internal error; say why, and exit as a
// runtime fault (figures are written after the robot has stopped).
int onPlplotExit(const char* message) {
  std::fprintf(stderr, "plots: PLplot failed: %s\n", message);
  return kExitRuntimeFault;
}

void requireWritable(const std::filesystem::path& file) {
  std::ofstream probe(file, std::ios::binary | std::ios::trunc);
  if (!probe) throw InputError("figure: cannot write " + file.string());
}

void drawOn(const char* device, const std::filesystem::path& file, PageSize page, const Drawing& draw) {
  requireWritable(file);
  plstream pls;
  pls.sexit(&onPlplotExit);
  pls.sdev(device);
  pls.sfnam(file.string().c_str());
  pls.spage(0, 0, page.width_px, page.height_px, 0, 0);
  std::array<PLINT, kInkCount> r{}, g{}, b{};
  for (std::size_t i = 0; i < kPalette.size(); ++i) {
    r[i] = kPalette[i].r;
    g[i] = kPalette[i].g;
    b[i] = kPalette[i].b;
  }
  pls.scmap0(r.data(), g.data(), b.data(), kInkCount);
  pls.init();
  pls.sfont(PL_FCI_SANS, PL_FCI_UPRIGHT, PL_FCI_MEDIUM);
  pls.adv(0);  // the page exists from here on: its size and the text height can be read
  PLFLT default_mm = 0, height_mm = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  pls.gchr(default_mm, height_mm);
  pls.gspa(x0, x1, y0, y1);
  const double char_px = height_mm * page.width_px / std::max(1e-9, x1 - x0);
  g_text_scale = char_px > 0 ? kCharPx / char_px : 1.0;
  setTextSize(pls, 1.0);
  draw(pls);
  // plstream's destructor ends the stream and writes the file.
}

}  // namespace

double textScale(double relative) { return g_text_scale * relative; }

void setTextSize(plstream& pls, double relative) { pls.schr(0.0, textScale(relative)); }

Ink seriesInk(std::size_t i) {
  constexpr std::array<Ink, 8> kCycle{kBlue, kOrange, kGreen, kRed, kPurple, kBrown, kPink, kCyan};
  return kCycle[i % kCycle.size()];
}

FigureFiles writeFigure(const std::filesystem::path& stem, PageSize page, const Drawing& draw) {
  const FigureFiles files = figureFiles(stem);
  std::lock_guard<std::mutex> lock(plplotMutex());
  drawOn("pngcairo", files.png, page, draw);
  drawOn("svg", files.svg, page, draw);
  return files;
}

}  // namespace detail
}  // namespace cp::plots
