// Real photos (libapriltag's own test data): `detect`'s still-image defaults
// find >= 95 % of the tags, with corners where libapriltag's reference puts
// them. The photos live outside the repository, in ../shared/data/apriltag_photos
// next to the source tree (CP_APRILTAG_PHOTOS overrides the folder); every
// <name>.jpg with a <name>.txt of expected corners there is checked.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "perception/tag_detector.hpp"

namespace cp::perception {
namespace {

namespace fs = std::filesystem;

struct Expected {
  int id = -1;
  std::array<cp::Vec2, 4> corners{};
};

// Lines `id, (x y), (x y), (x y), (x y)` in libapriltag's pixels and corner order.
std::vector<Expected> readExpected(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Expected> out;
  const std::regex line_re(
      R"(^\s*(\d+)\s*,\s*\(([-\d.eE]+)\s+([-\d.eE]+)\)\s*,\s*\(([-\d.eE]+)\s+([-\d.eE]+)\)\s*,\s*\(([-\d.eE]+)\s+([-\d.eE]+)\)\s*,\s*\(([-\d.eE]+)\s+([-\d.eE]+)\)\s*$)");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, line_re)) continue;
    Expected e;
    e.id = std::stoi(m[1]);
    for (int k = 0; k < 4; ++k) e.corners[static_cast<std::size_t>(k)] = {std::stod(m[2 + 2 * k]), std::stod(m[3 + 2 * k])};
    out.push_back(e);
  }
  return out;
}

fs::path photoFolder() {
  if (const char* env = std::getenv("CP_APRILTAG_PHOTOS")) return env;
  return fs::path(CP_SOURCE_DIR) / ".." / "shared" / "data" / "apriltag_photos";
}

double worstCornerError(const TagDetection& d, const Expected& e) {
  double worst = 0.0;
  for (std::size_t k = 0; k < 4; ++k) worst = std::max(worst, (d.corners[k] - e.corners[k]).norm());
  return worst;
}

TEST(RealPhotos, StillImageDefaultsFindNearlyEveryTag) {
  const fs::path dir = photoFolder();
  if (!fs::is_directory(dir))
    GTEST_SKIP() << "no real photos: " << dir.string()
                 << " is absent (libapriltag's test photos with their .txt of expected corners)";
  const TagDetector detector(DetectorParams::stillImage());
  int expected_total = 0, found_total = 0, photos = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path img_path = entry.path();
    if (img_path.extension() != ".jpg" && img_path.extension() != ".png") continue;
    fs::path txt = img_path;
    txt.replace_extension(".txt");
    if (!fs::exists(txt)) continue;
    const std::vector<Expected> expected = readExpected(txt);
    ASSERT_FALSE(expected.empty()) << txt << ": no expected tags parsed";
    const cv::Mat img = cv::imread(img_path.string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(img.empty()) << img_path << ": cannot read";
    const std::vector<TagDetection> dets = detector.detect(img);
    int found = 0;
    double worst_matched = 0.0;
    for (const Expected& e : expected) {
      double best = 1e9;
      for (const TagDetection& d : dets)
        if (d.id == e.id) best = std::min(best, worstCornerError(d, e));
      // libapriltag's own test accepts a match within 2 px per corner.
      if (best <= 2.0) {
        ++found;
        worst_matched = std::max(worst_matched, best);
      }
    }
    std::printf("%s: %d of %zu tags within 2 px (%zu detections, worst matched corner %.2f px)\n",
                img_path.filename().string().c_str(), found, expected.size(), dets.size(), worst_matched);
    // A detection that matches no expected tag is a false positive.
    int unmatched = 0;
    for (const TagDetection& d : dets) {
      bool matched = false;
      for (const Expected& e : expected) matched = matched || (d.id == e.id && worstCornerError(d, e) <= 2.0);
      unmatched += matched ? 0 : 1;
    }
    EXPECT_LE(unmatched, static_cast<int>(expected.size()) / 20) << img_path << ": detections matching no expected tag";
    expected_total += static_cast<int>(expected.size());
    found_total += found;
    ++photos;
  }
  if (photos == 0) GTEST_SKIP() << dir.string() << " holds no photo with a .txt of expected corners";
  EXPECT_GE(found_total, 0.95 * expected_total) << found_total << " of " << expected_total << " tags";
}

}  // namespace
}  // namespace cp::perception
