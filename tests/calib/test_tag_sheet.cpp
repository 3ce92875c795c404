// Printable tag sheets: the black border measures the requested size at the
// requested DPI, the tag decodes to its id with its top at the top, and bad
// requests write nothing.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>

#include "calib/tag_sheet.hpp"
#include "core/errors.hpp"
#include "perception/tag_detector.hpp"

using namespace cp;
using namespace cp::calib;

namespace {
/// Extent (pixels) of the widest run of dark pixels along the middle row of the tag.
int blackEdgeWidth(const cv::Mat& sheet, int row) {
  int first = -1, last = -1;
  for (int x = 0; x < sheet.cols; ++x)
    if (sheet.at<unsigned char>(row, x) < 128) {
      if (first < 0) first = x;
      last = x;
    }
  return first < 0 ? 0 : last - first + 1;
}
}  // namespace

TEST(TagSheet, BlackBorderHasTheRequestedSizeAtTheRequestedDpi) {
  perception::TagFamilyHandle family("tag36h11");
  for (const auto& [size, dpi] : {std::pair{0.16, 300}, std::pair{0.10, 150}, std::pair{0.05, 600}}) {
    TagSheetParams p;
    p.dpi = dpi;
    const cv::Mat sheet = renderTagSheet(family, {10, size, ""}, p);
    const int expected = static_cast<int>(std::lround(size / 0.0254 * dpi));
    // The first cell row inside the border is black all across the border.
    const int margin = static_cast<int>(std::lround(p.margin_m / 0.0254 * dpi));
    const int text_px = std::max(12, static_cast<int>(std::lround(p.text_height_m / 0.0254 * dpi)));
    const double cell = static_cast<double>(expected) / family.widthAtBorder();
    const int row = margin + 2 * text_px + static_cast<int>(std::lround(1.5 * cell));
    const int measured = blackEdgeWidth(sheet, row);
    std::printf("size %.2f m at %d DPI: black edge %d px, expected %d px\n", size, dpi, measured, expected);
    EXPECT_NEAR(measured, expected, 1);
  }
}

TEST(TagSheet, TheTagDecodesToItsIdWithItsTopUp) {
  perception::TagFamilyHandle family("tag36h11");
  TagSheetParams p;
  p.dpi = 100;
  const cv::Mat sheet = renderTagSheet(family, {23, 0.12, "robot"}, p);
  perception::DetectorParams dp;
  perception::TagDetector detector(dp);
  const auto dets = detector.detect(sheet);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].id, 23);
  // libapriltag's corners: [2] top-right, [3] top-left for an upright tag.
  EXPECT_LT(dets[0].corners[3].y(), dets[0].corners[0].y());
  EXPECT_LT(dets[0].corners[2].y(), dets[0].corners[1].y());
  EXPECT_LT(dets[0].corners[3].x(), dets[0].corners[2].x());
}

TEST(TagSheet, WritesOneFilePerTagOfTheLayout) {
  perception::TagLayout layout;
  layout.robot = {0, 0.16, 0.3, 0.0, Vec2::Zero()};
  layout.object = {1, 0.10, 0.2, 0.0, Vec2::Zero()};
  layout.anchors = {{10, 0.16, 0.0, 0.0, 0.0}, {11, 0.16, 2.0, 0.0, M_PI / 2}};
  const auto tags = tagsOfLayout(layout);
  ASSERT_EQ(tags.size(), 4u);
  EXPECT_EQ(tags[3].id, 11);
  EXPECT_NE(tags[3].role.find("anchor"), std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "cp_calib_tags";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  TagSheetParams p;
  p.dpi = 72;
  const auto files = writeTagSheets(perception::TagFamilyHandle("tag36h11"), tags, p, dir);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[1].filename().string(), "tag36h11_1_100mm.png");
  for (const auto& f : files) EXPECT_FALSE(cv::imread(f.string()).empty()) << f;
}

TEST(TagSheet, BadRequestsAreInputErrorsAndWriteNothing) {
  perception::TagFamilyHandle family("tag36h11");
  TagSheetParams p;
  EXPECT_THROW(renderTagSheet(family, {5000, 0.16, ""}, p), InputError);  // id outside the family
  EXPECT_THROW(renderTagSheet(family, {1, -0.1, ""}, p), InputError);
  p.dpi = 0;
  EXPECT_THROW(renderTagSheet(family, {1, 0.16, ""}, p), InputError);
  const auto dir = std::filesystem::temp_directory_path() / "cp_calib_tags_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  p.dpi = 72;
  // The second tag is bad: not even the first may be written.
  EXPECT_THROW(writeTagSheets(family, {{1, 0.1, ""}, {99999, 0.1, ""}}, p, dir), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}
