// Tags ready to print: the A4 PDF draws each tag's black border at its
// declared size (measured on the page rendered by poppler's pdftoppm at
// 600 DPI, within 0.2 mm), its 10 cm check bar at 100 mm, several small tags
// on one page, a tag larger than the page over tiles with a warning; the PNG
// stores its DPI (pHYs).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "calib/png_dpi.hpp"
#include "calib/tag_pdf.hpp"
#include "fresh_dir.hpp"

using namespace cp;
using namespace cp::calib;
namespace fs = std::filesystem;

namespace {

constexpr int kDpi = 600;
constexpr double kMmPerPixel = 25.4 / kDpi;

/// Page `page` of the PDF as poppler renders it at 600 DPI, grey.
cv::Mat renderPage(const fs::path& pdf, int page) {
  const fs::path prefix = pdf.parent_path() / ("page" + std::to_string(page));
  const std::string cmd = "pdftoppm -r " + std::to_string(kDpi) + " -gray -singlefile -f " + std::to_string(page) +
                          " -l " + std::to_string(page) + " '" + pdf.string() + "' '" + prefix.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (pdftoppm: poppler-utils, scripts/setup.sh)";
  return cv::imread(prefix.string() + ".pgm", cv::IMREAD_GRAYSCALE);
}

struct Blob {
  double width_mm, height_mm;
};

/// The dark connected parts of the page larger than `min_mm` across, as
/// bounding boxes: a tag's black border (with the black cells touching it)
/// and the check bar; the text's glyphs are far smaller.
std::vector<Blob> darkBlobs(const cv::Mat& page, double min_mm) {
  cv::Mat dark;
  cv::threshold(page, dark, 128, 255, cv::THRESH_BINARY_INV);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8);
  std::vector<Blob> out;
  for (int i = 1; i < n; ++i) {
    const double w = stats.at<int>(i, cv::CC_STAT_WIDTH) * kMmPerPixel;
    const double h = stats.at<int>(i, cv::CC_STAT_HEIGHT) * kMmPerPixel;
    if (std::max(w, h) >= min_mm) out.push_back({w, h});
  }
  return out;
}

int pdfPages(const fs::path& pdf) {
  const fs::path info = pdf.string() + ".info";
  const std::string cmd = "pdfinfo '" + pdf.string() + "' > '" + info.string() + "'";
  if (std::system(cmd.c_str()) != 0) return -1;
  std::ifstream in(info);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("Pages:", 0) == 0) return std::stoi(line.substr(6));
  return -1;
}

}  // namespace

TEST(TagPdf, TheBlackBorderAndTheCheckBarMeasureTheirSizeOnTheRenderedA4Page) {
  perception::TagFamilyHandle family("tag36h11");
  for (const double size : {0.08, 0.16}) {
    const fs::path dir = cp::test::freshDir("tag_pdf_" + std::to_string(static_cast<int>(size * 1000)));
    const fs::path pdf = dir / "tags.pdf";
    const TagPdfResult r = writeTagPdf(family, {{7, size, "object"}}, TagPdfParams{}, pdf);
    EXPECT_EQ(r.pages, 1);
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    const cv::Mat page = renderPage(pdf, 1);
    ASSERT_FALSE(page.empty());
    // A4 at 600 DPI: 210 x 297 mm = 4961 x 7016 px (poppler rounds up).
    EXPECT_NEAR(page.cols * kMmPerPixel, 210.0, 0.1);
    EXPECT_NEAR(page.rows * kMmPerPixel, 297.0, 0.1);
    const auto blobs = darkBlobs(page, 20.0);
    ASSERT_EQ(blobs.size(), 2u) << "the tag and the check bar";
    const Blob& tag = std::abs(blobs[0].width_mm - blobs[0].height_mm) < 1.0 ? blobs[0] : blobs[1];
    const Blob& bar = &tag == &blobs[0] ? blobs[1] : blobs[0];
    std::printf("[measured] %.0f mm tag: black edge %.3f x %.3f mm; check bar %.3f mm (600 DPI, pdftoppm)\n",
                size * 1000, tag.width_mm, tag.height_mm, bar.width_mm);
    EXPECT_NEAR(tag.width_mm, size * 1000.0, 0.2);
    EXPECT_NEAR(tag.height_mm, size * 1000.0, 0.2);
    EXPECT_NEAR(bar.width_mm, 100.0, 0.2);
    EXPECT_NEAR(bar.height_mm, 3.0, 0.2);
  }
}

TEST(TagPdf, SmallTagsShareAPage) {
  perception::TagFamilyHandle family("tag36h11");
  const fs::path pdf = cp::test::freshDir("tag_pdf_small") / "tags.pdf";
  std::vector<TagPrint> tags;
  for (int id = 0; id < 6; ++id) tags.push_back({id, 0.04, ""});
  const TagPdfResult r = writeTagPdf(family, tags, TagPdfParams{}, pdf);
  EXPECT_EQ(r.pages, 1);
  EXPECT_EQ(pdfPages(pdf), 1);
  ASSERT_EQ(r.placed.size(), 6u);
  for (const auto& p : r.placed) EXPECT_EQ(p.page, 1);
  const auto blobs = darkBlobs(renderPage(pdf, 1), 20.0);
  int squares = 0;
  for (const auto& b : blobs)
    if (std::abs(b.width_mm - 40.0) < 0.2 && std::abs(b.height_mm - 40.0) < 0.2) ++squares;
  EXPECT_EQ(squares, 6);
}

TEST(TagPdf, ATagLargerThanThePageIsTiledWithAWarning) {
  perception::TagFamilyHandle family("tag36h11");
  const fs::path pdf = cp::test::freshDir("tag_pdf_large") / "tags.pdf";
  // The embedded scene's robot tag: 0.24 m, 0.30 m with its white ring.
  const TagPdfResult r = writeTagPdf(family, {{1, 0.05, ""}, {0, 0.24, "robot"}}, TagPdfParams{}, pdf);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("tag 0: 240.0 mm"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("2 x 2 tiles"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(r.pages, 5);  // the small tag's page, then four tiles
  EXPECT_EQ(pdfPages(pdf), 5);
  // The first tile holds the tag's top-left part: its black border's
  // corner, the border running to the tile's right and bottom edges.
  const auto blobs = darkBlobs(renderPage(pdf, 2), 20.0);
  bool corner = false;
  for (const auto& b : blobs) corner = corner || (b.width_mm > 150.0 && b.height_mm > 150.0);
  EXPECT_TRUE(corner);
}

TEST(PngDpi, ThePngStoresItsDpiAndKeepsItsPixels) {
  cv::Mat img(40, 30, CV_8UC1);
  cv::randu(img, 0, 255);
  for (const int dpi : {72, 300, 600}) {
    const std::string png = encodePngWithDpi(img, dpi);
    EXPECT_EQ(pngPixelsPerMetre(png), std::lround(dpi / 0.0254)) << dpi;
    const cv::Mat back = cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(back.empty()) << "a PNG decoders still read (chunk CRC right)";
    EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  }
  std::vector<unsigned char> plain;
  cv::imencode(".png", img, plain);
  EXPECT_EQ(pngPixelsPerMetre(std::string(plain.begin(), plain.end())), 0) << "OpenCV alone stores no DPI";
}
