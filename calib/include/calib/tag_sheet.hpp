#pragma once
// Printable AprilTag sheets: one PNG per tag, at an exact physical size for a
// given DPI, with the family, id and size printed beside the tag and its top
// marked (the top as docs/formats.md defines it for mounting).
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "perception/tag_family.hpp"
#include "perception/tag_layout.hpp"

namespace cp::calib {

struct TagSheetParams {
  /// Edge of the black border, metres: the `size` of the scene's tags.
  double size_m = 0.16;
  /// Printer resolution; the PNG is drawn so that, printed at this DPI and
  /// 100 % scale, the black border measures size_m.
  int dpi = 300;
  /// White paper around the tag's own white ring, metres (room to cut).
  double margin_m = 0.01;
  /// Height of the label text, metres.
  double text_height_m = 0.004;
};

/// One tag to print.
struct TagPrint {
  int id = -1;
  double size_m = 0.0;
  std::string role;  // "robot", "object", "anchor at (x, y, yaw)", or empty
};

/// The tags of a scene layout (robot, object, anchors), each at its size.
std::vector<TagPrint> tagsOfLayout(const perception::TagLayout& layout);

/// Renders one sheet (CV_8UC1): the tag, "TOP" above it, and below it the
/// family, id, size and DPI. Throws InputError on a bad id, size or DPI.
cv::Mat renderTagSheet(const perception::TagFamilyHandle& family, const TagPrint& tag, const TagSheetParams& params);

/// Black-border edge in sheet pixels for a size and DPI.
int tagEdgePixels(double size_m, int dpi);

/// Writes one PNG per tag into `dir` as <family>_<id>_<mm>mm.png (atomic),
/// its DPI stored in a pHYs chunk. Returns the files written.
std::vector<std::filesystem::path> writeTagSheets(const perception::TagFamilyHandle& family,
                                                  const std::vector<TagPrint>& tags, const TagSheetParams& params,
                                                  const std::filesystem::path& dir);

}  // namespace cp::calib
