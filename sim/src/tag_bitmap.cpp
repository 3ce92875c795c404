#include "tag_bitmap.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

#include <cstdlib>
#include <memory>

#include "core/errors.hpp"

namespace cp::sim {

namespace {
struct FamilyFns {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};
constexpr FamilyFns kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag36h10", tag36h10_create, tag36h10_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
    {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
};
}  // namespace

std::vector<TagBitmap> loadTagBitmaps(const std::string& family, const std::vector<int>& ids) {
  const FamilyFns* fns = nullptr;
  std::string known;
  for (const FamilyFns& f : kFamilies) {
    if (family == f.name) fns = &f;
    known += std::string(known.empty() ? "" : ", ") + f.name;
  }
  if (fns == nullptr) throw InputError("unknown tag family '" + family + "' (known: " + known + ")");
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> fam(fns->create(), fns->destroy);
  std::vector<TagBitmap> out;
  for (int id : ids) {
    if (id < 0 || static_cast<std::uint32_t>(id) >= fam->ncodes)
      throw InputError("tag id " + std::to_string(id) + " is not in family " + family + " (0.." +
                       std::to_string(fam->ncodes - 1) + ")");
    image_u8_t* im = apriltag_to_image(fam.get(), id);
    TagBitmap b;
    b.id = id;
    b.total_width = im->width;
    b.width_at_border = fam->width_at_border;
    b.cells.resize(static_cast<std::size_t>(im->width) * im->height);
    for (int r = 0; r < im->height; ++r)
      for (int c = 0; c < im->width; ++c)
        b.cells[static_cast<std::size_t>(r) * im->width + c] = im->buf[r * im->stride + c] > 127 ? 255 : 0;
    // Debian's libapriltag does not export image_u8_destroy; the image is two
    // calloc'd blocks (image_u8_create_stride), so free them as it would.
    std::free(im->buf);
    std::free(im);
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace cp::sim
