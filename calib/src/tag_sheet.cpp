#include "calib/tag_sheet.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

#include "calib/png_dpi.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace cp::calib {

namespace {
constexpr double kMetresPerInch = 0.0254;

int metresToPixels(double m, int dpi) { return static_cast<int>(std::lround(m / kMetresPerInch * dpi)); }

void putCentred(cv::Mat& img, const std::string& text, int centre_x, int baseline_y, double scale, int thickness) {
  int base = 0;
  const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &base);
  cv::putText(img, text, {centre_x - s.width / 2, baseline_y}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0),
              thickness, cv::LINE_AA);
}
}  // namespace

int tagEdgePixels(double size_m, int dpi) { return metresToPixels(size_m, dpi); }

std::vector<TagPrint> tagsOfLayout(const perception::TagLayout& layout) {
  std::vector<TagPrint> out;
  if (layout.robot.id >= 0) out.push_back({layout.robot.id, layout.robot.size, "robot"});
  if (layout.object.id >= 0) out.push_back({layout.object.id, layout.object.size, "object"});
  for (const auto& a : layout.anchors) {
    char role[96];
    std::snprintf(role, sizeof role, "anchor at x %.3f y %.3f yaw %.1f deg", a.x, a.y, a.yaw * 180.0 / M_PI);
    out.push_back({a.id, a.size, role});
  }
  return out;
}

cv::Mat renderTagSheet(const perception::TagFamilyHandle& family, const TagPrint& tag, const TagSheetParams& p) {
  if (!(tag.size_m > 0.0) || !std::isfinite(tag.size_m) || tag.size_m > 2.0)
    throw InputError("tag " + std::to_string(tag.id) + ": size must be in (0, 2] metres (got " +
                     std::to_string(tag.size_m) + ")");
  if (p.dpi < 30 || p.dpi > 2400) throw InputError("--dpi: must be 30..2400 (got " + std::to_string(p.dpi) + ")");
  const cv::Mat bitmap = family.bitmap(tag.id);  // InputError on a bad id
  const int border_cells = family.widthAtBorder();
  const int total_cells = family.totalWidth();
  const int edge_px = tagEdgePixels(tag.size_m, p.dpi);
  if (edge_px < 2 * border_cells)
    throw InputError("tag " + std::to_string(tag.id) + ": " + std::to_string(tag.size_m) + " m at " +
                     std::to_string(p.dpi) + " DPI is too small to print (" + std::to_string(edge_px) + " px)");
  // The bitmap's cells scaled so the black border spans exactly edge_px: the
  // whole bitmap (with its white ring) spans total/border times that.
  const double cell_px = static_cast<double>(edge_px) / border_cells;
  const int bitmap_px = static_cast<int>(std::lround(cell_px * total_cells));
  const int ring_px = (bitmap_px - edge_px) / 2;

  const int margin = metresToPixels(p.margin_m, p.dpi);
  const int text_px = std::max(12, metresToPixels(p.text_height_m, p.dpi));
  const double scale = text_px / 22.0;  // FONT_HERSHEY_SIMPLEX caps are ~22 px at scale 1
  const int thickness = std::max(1, text_px / 10);
  const int line = text_px * 2;
  const int width = bitmap_px + 2 * margin;
  const int height = margin + line + bitmap_px + 3 * line + margin;
  cv::Mat sheet(height, width, CV_8UC1, cv::Scalar(255));

  const int tag_x = margin;
  const int tag_y = margin + line;
  // Nearest-neighbour sampling of the cell grid, each cell edge rounded to the
  // closest pixel, so the black border lands on exactly edge_px pixels.
  for (int y = 0; y < bitmap_px; ++y) {
    const int cy = std::clamp(static_cast<int>(std::floor((y - ring_px) / cell_px + (total_cells - border_cells) / 2.0)),
                              0, total_cells - 1);
    for (int x = 0; x < bitmap_px; ++x) {
      const int cx = std::clamp(
          static_cast<int>(std::floor((x - ring_px) / cell_px + (total_cells - border_cells) / 2.0)), 0,
          total_cells - 1);
      sheet.at<unsigned char>(tag_y + y, tag_x + x) = bitmap.at<unsigned char>(cy, cx);
    }
  }
  // Thin cut marks at the bitmap's outer corners, outside the white ring.
  const int tick = std::max(2, margin / 2);
  for (const cv::Point c : {cv::Point(tag_x, tag_y), cv::Point(tag_x + bitmap_px, tag_y),
                            cv::Point(tag_x, tag_y + bitmap_px), cv::Point(tag_x + bitmap_px, tag_y + bitmap_px)}) {
    const int sx = c.x == tag_x ? -1 : 1, sy = c.y == tag_y ? -1 : 1;
    cv::line(sheet, c, c + cv::Point(sx * tick, 0), cv::Scalar(128), 1);
    cv::line(sheet, c, c + cv::Point(0, sy * tick), cv::Scalar(128), 1);
  }

  const int cx = width / 2;
  putCentred(sheet, "^ TOP ^", cx, tag_y - line / 3, scale, thickness);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s  id %d", family.name().c_str(), tag.id);
  putCentred(sheet, buf, cx, tag_y + bitmap_px + line, scale, thickness);
  std::snprintf(buf, sizeof buf, "black edge %.1f mm - print at %d DPI, 100%% scale", tag.size_m * 1000.0, p.dpi);
  putCentred(sheet, buf, cx, tag_y + bitmap_px + 2 * line, scale * 0.8, thickness);
  if (!tag.role.empty()) putCentred(sheet, tag.role, cx, tag_y + bitmap_px + 3 * line, scale * 0.8, thickness);
  return sheet;
}

std::vector<std::filesystem::path> writeTagSheets(const perception::TagFamilyHandle& family,
                                                  const std::vector<TagPrint>& tags, const TagSheetParams& params,
                                                  const std::filesystem::path& dir) {
  if (tags.empty()) throw InputError("no tags to print (the scene names none; use --ids)");
  // Render every sheet before writing any, so a bad id writes nothing.
  std::vector<std::pair<std::filesystem::path, cv::Mat>> sheets;
  for (const auto& t : tags) {
    char name[128];
    std::snprintf(name, sizeof name, "%s_%d_%dmm.png", family.name().c_str(), t.id,
                  static_cast<int>(std::lround(t.size_m * 1000.0)));
    sheets.emplace_back(dir / name, renderTagSheet(family, t, params));
  }
  std::vector<std::filesystem::path> written;
  for (const auto& [file, img] : sheets) {
    // With its DPI stored (pHYs), so it prints at 100 % as its size says.
    writeFileAtomically(file, encodePngWithDpi(img, params.dpi));
    written.push_back(file);
  }
  return written;
}

}  // namespace cp::calib
