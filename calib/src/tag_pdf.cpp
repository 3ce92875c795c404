#include "calib/tag_pdf.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "core/errors.hpp"

namespace cp::calib {

namespace {

constexpr double kPointsPerMetre = 72.0 / 0.0254;  // PDF user space: 1/72 inch
constexpr double kCheckBar = 0.100;                // m, the bar every page carries
constexpr const char* kFont = "DejaVu Sans";

double pt(double metres) { return metres * kPointsPerMetre; }

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

/// One tag laid out: its labels and the box it takes (points).
struct Item {
  const TagPrint* tag = nullptr;
  double edge = 0, ring = 0;  // black border, bitmap with its white ring
  std::vector<std::string> below;
  double width = 0, height = 0;
  int page = 0;
  double x = 0, y = 0;        // the box's top-left corner
  int tiles_x = 1, tiles_y = 1;
};

struct Page {
  double width, height, margin, line, text;
  double box_x, box_y, box_w, box_h;  // where tags go (between the header and the check bar)
};

Page pageOf(const TagPdfParams& p) {
  Page g{};
  g.width = pt(p.page_width_m);
  g.height = pt(p.page_height_m);
  g.margin = pt(p.margin_m);
  g.text = pt(p.text_height_m);
  g.line = 1.6 * g.text;
  const double header = 2.0 * g.line;
  const double footer = pt(0.003) + 3.0 * g.line;  // the bar (3 mm) and its label
  g.box_x = g.margin;
  g.box_y = g.margin + header;
  g.box_w = g.width - 2.0 * g.margin;
  g.box_h = g.height - 2.0 * g.margin - header - footer;
  return g;
}

double textWidth(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void textAt(cairo_t* cr, const std::string& s, double x, double baseline) {
  cairo_move_to(cr, x, baseline);
  cairo_show_text(cr, s.c_str());
}

void textCentred(cairo_t* cr, const std::string& s, double centre_x, double baseline) {
  textAt(cr, s, centre_x - textWidth(cr, s) / 2.0, baseline);
}

/// The tag's black cells at (x, y) (top-left of the bitmap with its white
/// ring), one rectangle per run of black cells in a row, filled at once.
void drawTag(cairo_t* cr, const cv::Mat& bitmap, double x, double y, double cell) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (int r = 0; r < bitmap.rows; ++r) {
    int c = 0;
    while (c < bitmap.cols) {
      if (bitmap.at<unsigned char>(r, c) >= 128) {
        ++c;
        continue;
      }
      const int start = c;
      while (c < bitmap.cols && bitmap.at<unsigned char>(r, c) < 128) ++c;
      cairo_rectangle(cr, x + start * cell, y + r * cell, (c - start) * cell, cell);
    }
  }
  cairo_fill(cr);
}

void drawPageFrame(cairo_t* cr, const Page& g, const std::string& family, int page, int pages) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, g.text);
  textAt(cr,
         "corridor_push tags: " + family + ", page " + std::to_string(page) + " of " + std::to_string(pages) +
             ". Print at actual size (100 %, no fit to page).",
         g.margin, g.margin + g.line);
  // The check bar: exactly 100 mm of black, 3 mm high, above its label.
  const double bar_y = g.height - g.margin - 3.0 * g.line - pt(0.003);
  cairo_rectangle(cr, g.margin, bar_y, pt(kCheckBar), pt(0.003));
  cairo_fill(cr);
  textAt(cr, "10 cm check bar: measure it with a ruler; if it is not 100 mm, the tags are not their size either.",
         g.margin, bar_y + pt(0.003) + 1.2 * g.line);
}

void drawLabels(cairo_t* cr, const Page& g, const Item& it, double centre_x, double ring_top) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, g.text);
  textCentred(cr, "^ TOP ^", centre_x, ring_top - 0.4 * g.line);
  double baseline = ring_top + it.ring + g.line;
  for (const auto& s : it.below) {
    textCentred(cr, s, centre_x, baseline);
    baseline += g.line;
  }
}

}  // namespace

TagPdfResult writeTagPdf(const perception::TagFamilyHandle& family, const std::vector<TagPrint>& tags,
                         const TagPdfParams& params, const std::filesystem::path& file) {
  if (tags.empty()) throw InputError("no tags to print (the scene names none; use --ids)");
  const Page g = pageOf(params);
  const int border = family.widthAtBorder(), total = family.totalWidth();
  std::vector<cv::Mat> bitmaps;
  std::vector<Item> items(tags.size());

  // Text extents need a context: a throwaway recording surface.
  cairo_surface_t* probe = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, nullptr);
  cairo_t* pcr = cairo_create(probe);
  cairo_select_font_face(pcr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(pcr, g.text);
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const TagPrint& t = tags[i];
    if (!(t.size_m > 0.0) || !std::isfinite(t.size_m) || t.size_m > 2.0)
      throw InputError("tag " + std::to_string(t.id) + ": size must be in (0, 2] metres (got " +
                       std::to_string(t.size_m) + ")");
    bitmaps.push_back(family.bitmap(t.id));  // InputError on a bad id
    Item& it = items[i];
    it.tag = &t;
    it.edge = pt(t.size_m);
    it.ring = it.edge * total / border;
    it.below = {family.name() + "  id " + std::to_string(t.id), format("black edge %.1f mm", t.size_m * 1000.0)};
    if (!t.role.empty()) it.below.push_back(t.role);
    it.width = it.ring;
    for (const auto& s : it.below) it.width = std::max(it.width, textWidth(pcr, s));
    it.height = g.line + it.ring + (static_cast<double>(it.below.size()) + 0.5) * g.line;
  }
  cairo_destroy(pcr);
  cairo_surface_destroy(probe);

  // Rows left to right, top to bottom, a new page when one is full; a tag
  // that fits no page gets pages of its own after them, one per tile.
  TagPdfResult result;
  int page = 1;
  double x = g.box_x, y = g.box_y, row = 0;
  bool page_used = false;
  std::vector<Item*> tiled;
  for (Item& it : items) {
    // The white ring is blank paper: it may reach into the page's margin
    // (a 0.16 m tag's 0.20 m ring on A4's 0.21 m width), alone on its row,
    // centred; the black border and the labels must lie within the margins.
    const bool wide = it.width > g.box_w;
    const double labels = it.width > it.ring ? it.width : 0.0;
    if (it.height > g.box_h || (wide && (it.ring > g.width || it.edge > g.box_w || labels > g.box_w))) {
      tiled.push_back(&it);
      continue;
    }
    if (x > g.box_x && (wide || x + it.width > g.box_x + g.box_w + 1e-9))
      x = g.box_x, y += row + pt(params.gap_m), row = 0;
    if (y + it.height > g.box_y + g.box_h + 1e-9) ++page, x = g.box_x, y = g.box_y, row = 0;
    it.page = page, it.x = wide ? (g.width - it.width) / 2.0 : x, it.y = y;
    page_used = true;
    x = wide ? g.box_x + g.box_w + 1.0 : x + it.width + pt(params.gap_m);  // a wide tag ends its row
    row = std::max(row, it.height);
  }
  int next_page = page_used ? page + 1 : 1;
  const double tile_w = g.box_w, tile_h = g.box_h - 4.0 * g.line;  // a tile's label above and below
  for (Item* it : tiled) {
    it->tiles_x = static_cast<int>(std::ceil(it->ring / tile_w - 1e-9));
    it->tiles_y = static_cast<int>(std::ceil(it->ring / tile_h - 1e-9));
    it->page = next_page;
    next_page += it->tiles_x * it->tiles_y;
    const int n = it->tiles_x * it->tiles_y;
    result.warnings.push_back(
        "tag " + std::to_string(it->tag->id) + ": " + format("%.1f mm (with its white ring %.1f mm)", it->tag->size_m * 1e3,
                                                             it->ring / kPointsPerMetre * 1e3) +
        " is larger than an A4 page's printable " +
        format("%.0f x %.0f mm", g.box_w / kPointsPerMetre * 1e3, g.box_h / kPointsPerMetre * 1e3) + ": split into " +
        std::to_string(it->tiles_y) + " x " + std::to_string(it->tiles_x) + " tiles (pages " +
        std::to_string(it->page) + "-" + std::to_string(it->page + n - 1) +
        ") to cut along the grey lines and tape edge to edge; or print its PNG on a larger sheet");
  }
  result.pages = next_page - 1;

  const std::filesystem::path tmp = file.string() + ".tmp";
  cairo_surface_t* surface = cairo_pdf_surface_create(tmp.c_str(), g.width, g.height);
  cairo_t* cr = cairo_create(surface);
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (int p = 1; p <= result.pages; ++p) {
    drawPageFrame(cr, g, family.name(), p, result.pages);
    for (std::size_t i = 0; i < items.size(); ++i) {
      Item& it = items[i];
      const double cell = it.edge / border;
      const double ring_inset = (it.ring - it.edge) / 2.0;
      if (std::find(tiled.begin(), tiled.end(), &it) == tiled.end()) {
        if (it.page != p) continue;
        const double cx = it.x + it.width / 2.0;
        const double ring_x = cx - it.ring / 2.0, ring_y = it.y + g.line;
        drawTag(cr, bitmaps[i], ring_x, ring_y, cell);
        drawLabels(cr, g, it, cx, ring_y);
        result.placed.push_back({it.tag->id, p, (ring_x + ring_inset) / kPointsPerMetre,
                                   (ring_y + ring_inset) / kPointsPerMetre, it.tag->size_m, 1});
        continue;
      }
      const int first = it.page, n = it.tiles_x * it.tiles_y;
      if (p < first || p >= first + n) continue;
      const int k = p - first, tr = k / it.tiles_x, tc = k % it.tiles_x;
      // This tile's part of the bitmap, at true scale, clipped to the tile.
      const double clip_x = g.box_x, clip_y = g.box_y + 2.0 * g.line;
      const double part_w = std::min(tile_w, it.ring - tc * tile_w), part_h = std::min(tile_h, it.ring - tr * tile_h);
      const double ring_x = clip_x - tc * tile_w, ring_y = clip_y - tr * tile_h;
      cairo_save(cr);
      cairo_rectangle(cr, clip_x, clip_y, part_w, part_h);
      cairo_clip(cr);
      drawTag(cr, bitmaps[i], ring_x, ring_y, cell);
      cairo_restore(cr);
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);  // the cut lines: the tile's edges
      cairo_set_line_width(cr, 0.3);
      cairo_rectangle(cr, clip_x, clip_y, part_w, part_h);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_font_size(cr, g.text);
      textAt(cr,
             family.name() + "  id " + std::to_string(it.tag->id) + format(", black edge %.1f mm", it.tag->size_m * 1e3) +
                 ": tile row " + std::to_string(tr + 1) + " of " + std::to_string(it.tiles_y) + ", column " +
                 std::to_string(tc + 1) + " of " + std::to_string(it.tiles_x) + (tr == 0 ? " (top row: TOP)" : ""),
             g.box_x, clip_y - 0.6 * g.line);
      textAt(cr, "cut along the grey lines, tape the tiles edge to edge", g.box_x, clip_y + part_h + 1.2 * g.line);
      if (k == 0)
        result.placed.push_back({it.tag->id, p, (ring_x + ring_inset) / kPointsPerMetre,
                                 (ring_y + ring_inset) / kPointsPerMetre, it.tag->size_m, n});
    }
    cairo_show_page(cr);
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  std::error_code ec;
  if (status != CAIRO_STATUS_SUCCESS) {
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string() + ": cannot write the PDF (" + cairo_status_to_string(status) + ")");
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string() + ": cannot write the PDF (" + why + ")");
  }
  return result;
}

}  // namespace cp::calib
