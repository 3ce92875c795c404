#include "plots/heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bars.hpp"
#include "core/errors.hpp"
#include "figure_stream.hpp"
#include "panel.hpp"

namespace cp::plots {

namespace {
using namespace detail;

/// Tick labels at the bin edges: the axes run over bin indices (bins of
/// unequal width drawn equally wide), each integer tick is an edge.
struct EdgeLabels {
  std::vector<std::string> x, y;
};

std::string edgeText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void edgeLabels(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data) {
  const auto* labels = static_cast<const EdgeLabels*>(data);
  const std::vector<std::string>& list = axis == PL_X_AXIS ? labels->x : labels->y;
  const long k = std::lround(value);
  const bool on_edge = k >= 0 && k < static_cast<long>(list.size()) && std::abs(value - static_cast<double>(k)) < 1e-6;
  std::snprintf(label, static_cast<std::size_t>(length), "%s", on_edge ? list[static_cast<std::size_t>(k)].c_str() : "");
}

void requireEdges(const std::vector<double>& edges, const std::string& title, const char* axis) {
  bool ok = edges.size() >= 2;
  for (std::size_t i = 1; ok && i < edges.size(); ++i) ok = std::isfinite(edges[i]) && edges[i] > edges[i - 1];
  if (!ok) throw InputError("heat map (" + title + "): the " + axis + " bin edges must be at least two, increasing");
}

}  // namespace

FigureFiles writeHeatMap(const std::filesystem::path& stem, const HeatMap& map) {
  requireEdges(map.x_edges, map.title, "x");
  requireEdges(map.y_edges, map.title, "y");
  const std::size_t nx = map.x_edges.size() - 1, ny = map.y_edges.size() - 1;
  if (map.trials.size() != nx * ny || map.successes.size() != nx * ny)
    throw InputError("heat map (" + map.title + "): " + std::to_string(map.trials.size()) + " trial counts and " +
                     std::to_string(map.successes.size()) + " success counts for " + std::to_string(nx) + " x " +
                     std::to_string(ny) + " cells");
  for (std::size_t i = 0; i < nx * ny; ++i)
    if (map.trials[i] < 0 || map.successes[i] < 0 || map.successes[i] > map.trials[i])
      throw InputError("heat map (" + map.title + "): cell " + std::to_string(i) + " has " +
                       std::to_string(map.successes[i]) + " successes of " + std::to_string(map.trials[i]) + " trials");

  EdgeLabels labels;
  for (double e : map.x_edges) labels.x.push_back(edgeText(e));
  for (double e : map.y_edges) labels.y.push_back(edgeText(e));
  const Margins margins{6.5, 9.0, 4.4, 2.4};
  const PageSize page{static_cast<int>(110 * nx + (margins.left + margins.right) * kCharPx),
                      static_cast<int>(70 * ny + (margins.top + margins.bottom) * kCharPx + 40)};

  return writeFigure(stem, page, [&](plstream& pls) {
    // Red (0 %) through yellow (50 %) to green (100 %).
    const PLFLT pos[3] = {0.0, 0.5, 1.0}, r[3] = {0.84, 0.98, 0.20}, g[3] = {0.19, 0.85, 0.63}, b[3] = {0.15, 0.25, 0.27};
    pls.scmap1n(256);
    pls.scmap1l(true, 3, pos, r, g, b, nullptr);
    placePanel(pls, gridCells(1, 1)[0], margins, {0.0, static_cast<double>(nx)}, {0.0, static_cast<double>(ny)});
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const int n = map.trials[iy * nx + ix], s = map.successes[iy * nx + ix];
        const double x0 = static_cast<double>(ix), y0 = static_cast<double>(iy);
        char text[48];
        if (n > 0) {
          const double rate = static_cast<double>(s) / n;
          pls.col1(rate);
          std::snprintf(text, sizeof text, "%.0f%% (%d)", 100.0 * rate, n);
        } else {
          pls.col0(kUnknownGrey);
          std::snprintf(text, sizeof text, "-");
        }
        fillBar(pls, x0, x0 + 1.0, y0, y0 + 1.0);
        pls.col0(kBlack);
        setTextSize(pls, 0.85);
        pls.ptex(x0 + 0.5, y0 + 0.45, 1.0, 0.0, 0.5, text);
        setTextSize(pls, 1.0);
      }
    pls.col0(kBlack);
    pls.width(1.0);
    pls.slabelfunc(&edgeLabels, const_cast<EdgeLabels*>(&labels));
    pls.box("bcnsto", 1.0, 1, "bcnstvo", 1.0, 1);
    pls.slabelfunc(nullptr, nullptr);
    pls.mtex("b", 3.0, 0.5, 0.5, map.x_label.c_str());
    pls.mtex("l", 4.6, 0.5, 0.5, map.y_label.c_str());
    pls.mtex("t", 1.0, 0.5, 0.5, map.title.c_str());
    pls.mtex("r", 1.5, 0.5, 0.5, "cell: success rate (trials)");
  });
}

}  // namespace cp::plots
