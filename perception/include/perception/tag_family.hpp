#pragma once
// libapriltag tag families by name, and their bitmaps (for rendering tags in
// tests, printable sheets and simulators).
#include <opencv2/core.hpp>

#include <string>
#include <vector>

struct apriltag_family;  // libapriltag's family type, kept out of our headers

namespace cp::perception {

/// The family names libapriltag ships.
const std::vector<std::string>& tagFamilyNames();

/// Owns one libapriltag family, created by name. Move-only.
class TagFamilyHandle {
 public:
  TagFamilyHandle() = default;
  /// Throws cp::InputError "unknown tag family 'x' (known: ...)".
  explicit TagFamilyHandle(const std::string& name);
  ~TagFamilyHandle();
  TagFamilyHandle(TagFamilyHandle&&) noexcept;
  TagFamilyHandle& operator=(TagFamilyHandle&&) noexcept;
  TagFamilyHandle(const TagFamilyHandle&) = delete;
  TagFamilyHandle& operator=(const TagFamilyHandle&) = delete;

  apriltag_family* get() const { return family_; }
  const std::string& name() const { return name_; }
  int codeCount() const;
  /// Cells across the black border (8 for tag36h11).
  int widthAtBorder() const;
  /// Cells across the whole bitmap including the white ring (10 for tag36h11).
  int totalWidth() const;
  /// The tag's bitmap, CV_8UC1, totalWidth() square, one pixel per cell, as
  /// libapriltag draws it (its top row is the tag's top). InputError on a bad id.
  cv::Mat bitmap(int id) const;

 private:
  apriltag_family* family_ = nullptr;
  std::string name_;
};

}  // namespace cp::perception
