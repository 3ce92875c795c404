#pragma once
// Tag images from libapriltag (apriltag_to_image), kept as plain bitmaps.
#include <cstdint>
#include <string>
#include <vector>

namespace cp::sim {

struct TagBitmap {
  int id = 0;
  int total_width = 0;      ///< cells across the whole image (white border included)
  int width_at_border = 0;  ///< cells across the black border: the tag's "size"
  std::vector<std::uint8_t> cells;  ///< row-major, row 0 = the tag's top edge; 0 black, 255 white
  std::uint8_t at(int row, int col) const { return cells[static_cast<std::size_t>(row) * total_width + col]; }
};

/// Bitmaps of `ids` in `family`; throws cp::InputError for an unknown family
/// (listing the known ones) or an id outside the family.
std::vector<TagBitmap> loadTagBitmaps(const std::string& family, const std::vector<int>& ids);

}  // namespace cp::sim
