#include "plots/room_figure.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "figure_stream.hpp"
#include "legend.hpp"
#include "panel.hpp"
#include "series.hpp"
#include "trajectory_panel.hpp"
#include "world_layers.hpp"

namespace cp::plots {

namespace {
using namespace detail;

constexpr double kPlotWidthPx = 760.0;
const char* const kCross = "#[0x2715]";

// The k-th delivered object's colour: the series cycle without the robot's blue.
PLINT objectInk(int order) { return seriesInk(1 + static_cast<std::size_t>(order) % 7); }

void drawPolyline(plstream& pls, const std::vector<Vec2>& points, bool closed) {
  std::vector<double> x, y;
  for (const Vec2& p : points) x.push_back(p.x()), y.push_back(p.y());
  if (closed && !points.empty()) x.push_back(points.front().x()), y.push_back(points.front().y());
  drawBrokenLine(pls, x, y);
}

std::vector<LegendEntry> legendOf(const RoomFigure& f) {
  std::vector<LegendEntry> legend{{"robot", LegendEntry::Kind::Line, kBlue, 1, 1.0}};
  if (!f.receptacle.empty()) legend.push_back({"receptacle", LegendEntry::Kind::Line, kGoalInk, 1, 2.5});
  const bool any_delivered = std::any_of(f.objects.begin(), f.objects.end(), [](const auto& o) { return o.order >= 0; });
  const bool any_missed = std::any_of(f.objects.begin(), f.objects.end(), [](const auto& o) { return o.order < 0; });
  if (any_delivered) legend.push_back({"delivered: (k) its order", LegendEntry::Kind::Line, objectInk(0)});
  if (any_missed) legend.push_back({"not delivered", LegendEntry::Kind::Symbol, kBlack, 1, 2.0, kCross});
  legend.push_back({"start", LegendEntry::Kind::Line, kBlack, 2, 0.8});
  return legend;
}

}  // namespace

FigureFiles writeRoomFigure(const std::filesystem::path& stem, const RoomFigure& f) {
  const OccupancyGrid& map = *f.map;
  RangeBuilder xb, yb;
  addMapExtent(xb, yb, map);
  const Range xr = xb.padded(0.0), yr = yb.padded(0.0);
  const double aspect = std::clamp((yr.hi - yr.lo) / std::max(1e-6, xr.hi - xr.lo), 0.25, 1.6);
  const std::vector<LegendEntry> legend = legendOf(f);
  Margins margins = kWorldMargins;
  margins.right = std::max(margins.right, legendWidthChars(legend) + 0.5);
  const double title_h = f.title.empty() ? 0.0 : kPageTitleChars * kCharPx;
  const PageSize page{pageWidthFor(static_cast<int>(kPlotWidthPx + (margins.left + margins.right) * kCharPx), f.title),
                      static_cast<int>(kPlotWidthPx * aspect + (margins.bottom + margins.top) * kCharPx + title_h)};
  return writeFigure(stem, page, [&](plstream& pls) {
    drawPageTitle(pls, f.title);
    placePanel(pls, f.title.empty() ? Cell{} : belowPageTitle(page.height_px), margins, xr, yr,
               /*equal_aspect=*/true);
    drawOccupancy(pls, map);
    if (!f.receptacle.empty()) {
      pls.col0(kGoalInk);
      pls.width(2.5);
      drawPolyline(pls, f.receptacle, true);
    }
    pls.col0(kBlue);
    pls.width(1.0);
    drawPolyline(pls, f.robot_track, false);
    for (const RoomFigureObject& o : f.objects) {
      const PLINT ink = o.order >= 0 ? objectInk(o.order) : kBlack;
      pls.lsty(2);
      drawDisc(pls, o.start, o.radius, kBlack, 0.8);
      pls.lsty(1);
      pls.col0(ink);
      pls.width(2.0);
      drawPolyline(pls, o.track, false);
      drawDisc(pls, o.end, o.radius, ink, 2.0);
      if (o.order >= 0) {
        char label[16];
        std::snprintf(label, sizeof label, "(%d)", o.order + 1);
        pls.col0(ink);
        setTextSize(pls, 0.9);
        pls.ptex(o.end.x() + 1.1 * o.radius, o.end.y(), 1.0, 0.0, 0.0, label);  // right of its disc
        setTextSize(pls, 1.0);
      } else {
        const std::vector<double> x{o.end.x()}, y{o.end.y()};
        drawSymbols(pls, x, y, kBlack, 1.4, kCross);
      }
    }
    pls.width(1.0);
    drawFrame(pls, {"", "x [m]", "y [m]"}, {.grid = false});
    drawLegend(pls, legend);
  });
}

}  // namespace cp::plots
