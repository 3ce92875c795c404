#pragma once
// Tags ready to print: one PDF of A4 pages (vector, so true to scale at any
// printer resolution), the tags packed several to a page in rows, each with
// "TOP" above it and its family, id, black-edge length and role below, and
// on every page a 10 cm check bar to measure with a ruler before use. A tag
// that does not fit a page (with its white ring and labels) is drawn at its
// true size over several pages, one tile each, with alignment marks, and
// reported in the result's warnings.
#include <filesystem>
#include <string>
#include <vector>

#include "calib/tag_sheet.hpp"
#include "perception/tag_family.hpp"

namespace cp::calib {

struct TagPdfParams {
  double page_width_m = 0.210;   ///< A4 portrait
  double page_height_m = 0.297;
  /// Paper left blank at each edge: most printers cannot print the outer 4-6 mm.
  double margin_m = 0.010;
  double gap_m = 0.008;          ///< between tags
  double text_height_m = 0.0035; ///< label font size
};

/// Where a tag (or one tile of it) landed.
struct PlacedTag {
  int id = -1;
  int page = 0;            ///< 1-based
  double x_m = 0, y_m = 0; ///< the black border's top-left corner on the page (from its top-left), m
  double edge_m = 0;       ///< the black border's edge
  int tiles = 1;           ///< pages it spans (1: whole on one page)
};

struct TagPdfResult {
  int pages = 0;
  std::vector<PlacedTag> placed;      ///< one per tag (for a tiled tag: its first tile)
  std::vector<std::string> warnings;  ///< a tag larger than the page, naming it and its tiles
};

/// Lays out and writes the PDF atomically (a temporary renamed over `file`).
/// Throws InputError on a bad id or size (as renderTagSheet) and naming the
/// file when it cannot be written.
TagPdfResult writeTagPdf(const perception::TagFamilyHandle& family, const std::vector<TagPrint>& tags,
                         const TagPdfParams& params, const std::filesystem::path& file);

}  // namespace cp::calib
