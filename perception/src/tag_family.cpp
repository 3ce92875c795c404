#include "perception/tag_family.hpp"

#include <apriltag/apriltag.h>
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
#include <utility>

#include "core/errors.hpp"

namespace cp::perception {
namespace {

struct FamilyEntry {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

constexpr FamilyEntry kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag36h10", tag36h10_create, tag36h10_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
    {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
};

const FamilyEntry* findFamily(const std::string& name) {
  for (const auto& f : kFamilies)
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& tagFamilyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& f : kFamilies) v.emplace_back(f.name);
    return v;
  }();
  return names;
}

TagFamilyHandle::TagFamilyHandle(const std::string& name) : name_(name) {
  const FamilyEntry* f = findFamily(name);
  if (!f) {
    std::string known;
    for (const auto& n : tagFamilyNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown tag family '" + name + "' (known: " + known + ")");
  }
  family_ = f->create();
}

TagFamilyHandle::~TagFamilyHandle() {
  if (family_) findFamily(name_)->destroy(family_);
}

TagFamilyHandle::TagFamilyHandle(TagFamilyHandle&& o) noexcept
    : family_(std::exchange(o.family_, nullptr)), name_(std::move(o.name_)) {}

TagFamilyHandle& TagFamilyHandle::operator=(TagFamilyHandle&& o) noexcept {
  if (this != &o) {
    if (family_) findFamily(name_)->destroy(family_);
    family_ = std::exchange(o.family_, nullptr);
    name_ = std::move(o.name_);
  }
  return *this;
}

int TagFamilyHandle::codeCount() const { return family_ ? static_cast<int>(family_->ncodes) : 0; }
int TagFamilyHandle::widthAtBorder() const { return family_ ? family_->width_at_border : 0; }
int TagFamilyHandle::totalWidth() const { return family_ ? family_->total_width : 0; }

cv::Mat TagFamilyHandle::bitmap(int id) const {
  if (!family_) throw InputError("tag family not set");
  if (id < 0 || id >= codeCount())
    throw InputError("tag id " + std::to_string(id) + " is not in family " + name_ + " (0.." +
                     std::to_string(codeCount() - 1) + ")");
  image_u8_t* im = apriltag_to_image(family_, id);
  cv::Mat out(im->height, im->width, CV_8UC1);
  for (int r = 0; r < im->height; ++r)
    for (int c = 0; c < im->width; ++c) out.at<uint8_t>(r, c) = im->buf[r * im->stride + c];
  // image_u8_destroy is not exported by Debian's libapriltag; the image is
  // calloc'ed (struct and buffer), so free both as the library would.
  std::free(im->buf);
  std::free(im);
  return out;
}

}  // namespace cp::perception
