// Intrinsics from boards rendered through a known distorted camera: the
// calibration must recover it (focal lengths and principal point within 1 %,
// RMS under 0.3 px), reject a corrupted view, and refuse bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "board_scenes.hpp"
#include "calib/intrinsics.hpp"
#include "calib/view_collector.hpp"
#include "core/errors.hpp"

using namespace cp;
using namespace cp::calib;
using namespace cp::calib::test;

namespace {

BoardSpec chessboard() {
  BoardSpec s;
  s.type = BoardType::kChessboard;
  s.cols = 9;
  s.rows = 6;
  s.square = 0.025;
  return s;
}

BoardSpec charuco() {
  BoardSpec s;
  s.type = BoardType::kCharuco;
  s.cols = 7;
  s.rows = 5;
  s.square = 0.03;
  s.marker = 0.022;
  return s;
}

/// Views of every pose, detected once per board and kept: rendering and
/// detection dominate the run time of this suite.
std::vector<BoardView> detectAll(const BoardSpec& spec, bool spread = true) {
  static std::map<std::string, std::vector<BoardView>> cache;
  const std::string key = spec.describe() + (spread ? "/spread" : "/centred");
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  // The classic chessboard detector: ten times faster than the sector-based
  // default when the board is there, and as accurate after cornerSubPix
  // (FindsCornersToSubPixelAccuracy measures both); the suite stays quick.
  BoardDetectorParams dp;
  dp.chessboard_sector_based = false;
  BoardDetector detector(spec, dp);
  ViewCollectorParams p;
  p.select_informative = false;
  ViewCollector collector(detector, p);
  unsigned seed = 1;
  for (const auto& T : boardPoses(spec, spread)) {
    const cv::Mat img = renderBoard(spec, T, seed);
    collector.feed(img, "view" + std::to_string(seed));
    ++seed;
  }
  return cache[key] = collector.views();
}

void expectCloseToTruth(const IntrinsicsResult& r) {
  const CameraIntrinsics& t = trueCamera();
  std::printf("measured fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f rms %.4f px, %d views\n", r.camera.fx(),
              r.camera.fy(), r.camera.cx(), r.camera.cy(), r.camera.D[0], r.camera.D[1], r.rms_px, r.used_views);
  EXPECT_NEAR(r.camera.fx(), t.fx(), 0.01 * t.fx());
  EXPECT_NEAR(r.camera.fy(), t.fy(), 0.01 * t.fy());
  EXPECT_NEAR(r.camera.cx(), t.cx(), 0.01 * t.cx());
  EXPECT_NEAR(r.camera.cy(), t.cy(), 0.01 * t.cy());
  EXPECT_NEAR(r.camera.D[0], t.D[0], 0.03);
  EXPECT_LT(r.rms_px, 0.3);
  EXPECT_TRUE(r.acceptable()) << r.refusal;
}

}  // namespace

TEST(BoardScenes, EveryCornerOfEveryPoseIsInsideTheImage) {
  for (const BoardSpec& spec : {chessboard(), charuco()}) {
    BoardDetector d(spec);
    for (const auto& T : boardPoses(spec)) {
      for (int id = 0; id < spec.cornerCount(); ++id) {
        const cv::Point3f p = d.cornerPoint(id);
        const cv::Point2d px = trueRenderer().project(T * Eigen::Vector3d(p.x, p.y, p.z));
        EXPECT_GT(px.x, 8.0);
        EXPECT_GT(px.y, 8.0);
        EXPECT_LT(px.x, trueCamera().width - 8.0);
        EXPECT_LT(px.y, trueCamera().height - 8.0);
      }
    }
  }
}

namespace {
/// Largest distance of detected corners from their true projection. A
/// chessboard's corner order may start at either end (the board looks the same
/// turned by 180 degrees), so the nearer of the two orders counts.
double maxCornerError(const BoardView& view, const Eigen::Isometry3d& T) {
  double forward = 0, reversed = 0;
  const std::size_t n = view.image_points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point3f p = view.object_points[i];
    const cv::Point2d truth = trueRenderer().project(T * Eigen::Vector3d(p.x, p.y, 0));
    forward = std::max(forward, cv::norm(cv::Point2d(view.image_points[i]) - truth));
    reversed = std::max(reversed, cv::norm(cv::Point2d(view.image_points[n - 1 - i]) - truth));
  }
  return std::min(forward, reversed);
}
}  // namespace

TEST(BoardDetector, FindsCornersToSubPixelAccuracy) {
  // Both chessboard detectors and the ChArUco detector, on every pose.
  for (const bool sector_based : {true, false}) {
    BoardDetectorParams p;
    p.chessboard_sector_based = sector_based;
    BoardDetector d(chessboard(), p);
    double worst = 0;
    for (const auto& T : boardPoses(chessboard())) {
      const auto view = d.detect(renderBoard(chessboard(), T, 7));
      ASSERT_TRUE(view.has_value());
      ASSERT_EQ(view->image_points.size(), 54u);
      worst = std::max(worst, maxCornerError(*view, T));
    }
    std::printf("chessboard (%s): max corner error %.3f px\n", sector_based ? "sector-based" : "classic", worst);
    EXPECT_LT(worst, 0.4);
  }
  BoardDetector d(charuco());
  double worst = 0;
  std::size_t fewest = 1000;
  for (const auto& T : boardPoses(charuco())) {
    const auto view = d.detect(renderBoard(charuco(), T, 7));
    ASSERT_TRUE(view.has_value());
    fewest = std::min(fewest, view->image_points.size());
    worst = std::max(worst, maxCornerError(*view, T));
  }
  std::printf("charuco: max corner error %.3f px, fewest corners in a view %zu of 35\n", worst, fewest);
  EXPECT_LT(worst, 0.4);
  EXPECT_GE(fewest, 30u);
}

TEST(Intrinsics, RecoversTheCameraFromChessboardViews) {
  const auto views = detectAll(chessboard());
  ASSERT_GE(views.size(), 12u);
  const IntrinsicsResult r = calibrateIntrinsics(views, cv::Size(640, 480));
  expectCloseToTruth(r);
  for (const auto& v : r.views) EXPECT_FALSE(v.rejected) << v.source;
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Intrinsics, RecoversTheCameraFromCharucoViews) {
  const auto views = detectAll(charuco());
  ASSERT_GE(views.size(), 12u);
  const IntrinsicsResult r = calibrateIntrinsics(views, cv::Size(640, 480));
  expectCloseToTruth(r);
}

TEST(Intrinsics, RejectsTheWorstViewAndStillRecoversTheCamera) {
  auto views = detectAll(chessboard());
  ASSERT_GE(views.size(), 12u);
  // A view whose corners were found on a bent board: shifted by up to 4 px.
  BoardView bad = views[3];
  bad.source = "bent";
  cv::RNG rng(42);
  for (auto& p : bad.image_points) p += cv::Point2f(rng.uniform(-4.f, 4.f), rng.uniform(-4.f, 4.f));
  views.push_back(bad);
  const IntrinsicsResult r = calibrateIntrinsics(views, cv::Size(640, 480));
  ASSERT_EQ(r.views.size(), views.size());
  EXPECT_TRUE(r.views.back().rejected);
  int rejected = 0;
  for (const auto& v : r.views) rejected += v.rejected ? 1 : 0;
  EXPECT_EQ(rejected, 1);
  expectCloseToTruth(r);
}

TEST(Intrinsics, TooFewViewsIsBadInput) {
  auto views = detectAll(chessboard());
  views.resize(4);
  try {
    calibrateIntrinsics(views, cv::Size(640, 480));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too few"), std::string::npos) << e.what();
  }
}

TEST(Intrinsics, WarnsWhenTheViewsCoverOnlyTheCentre) {
  const auto views = detectAll(chessboard(), /*spread=*/false);
  ASSERT_GE(views.size(), 6u);
  const IntrinsicsResult r = calibrateIntrinsics(views, cv::Size(640, 480));
  std::printf("centred views: coverage %.2f, %zu warnings\n", r.coverage, r.warnings.size());
  EXPECT_LT(r.coverage, 0.5);
  bool coverage_warning = false;
  for (const auto& w : r.warnings) coverage_warning |= w.find("cover") != std::string::npos;
  EXPECT_TRUE(coverage_warning);
}

TEST(Intrinsics, RefusesAResultAboveTheRmsLimit) {
  const auto views = detectAll(chessboard());
  IntrinsicsParams p;
  p.max_rms_px = 0.001;  // below what any real corner detector achieves
  const IntrinsicsResult r = calibrateIntrinsics(views, cv::Size(640, 480), p);
  EXPECT_FALSE(r.acceptable());
  EXPECT_NE(r.refusal.find("RMS"), std::string::npos);
}

TEST(ViewCollector, AWrongBoardSizeFindsNothingAndSaysWhy) {
  BoardSpec wrong = chessboard();
  wrong.cols = 8;  // the images show 9x6
  BoardDetector d(wrong);
  ViewCollector c(d);
  const auto poses = boardPoses(chessboard());
  for (int i = 0; i < 3; ++i) c.feed(renderBoard(chessboard(), poses[static_cast<std::size_t>(i)], 3), "img");
  EXPECT_EQ(c.framesWithBoard(), 0);
  try {
    c.requireBoardSeen("'imgs/*.png'");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("8x6"), std::string::npos) << m;
    EXPECT_NE(m.find("--board"), std::string::npos) << m;
  }
}

TEST(ViewCollector, TakesARepeatedViewOnlyOnce) {
  const BoardSpec spec = chessboard();
  BoardDetector d(spec);
  ViewCollector c(d);  // selects informative views, as for a video
  const auto poses = boardPoses(spec);
  const cv::Mat a = renderBoard(spec, poses[0], 1);
  EXPECT_TRUE(c.feed(a, "f0").accepted);
  EXPECT_FALSE(c.feed(a, "f1").accepted);
  EXPECT_TRUE(c.feed(renderBoard(spec, poses[1], 2), "f2").accepted);
  EXPECT_EQ(c.views().size(), 2u);
}

TEST(ViewCollector, RejectsFramesOfAnotherSize) {
  BoardDetector d(chessboard());
  ViewCollector c(d);
  c.feed(cv::Mat(480, 640, CV_8U, cv::Scalar(128)), "a.png");
  EXPECT_THROW(c.feed(cv::Mat(240, 320, CV_8U, cv::Scalar(128)), "b.png"), InputError);
}

TEST(BoardSpec, ParsesInnerCornerCounts) {
  BoardSpec s;
  parseBoardSize("9x6", s);
  EXPECT_EQ(s.cols, 9);
  EXPECT_EQ(s.rows, 6);
  EXPECT_THROW(parseBoardSize("9", s), InputError);
  EXPECT_THROW(parseBoardSize("1x6", s), InputError);
  EXPECT_THROW(parseBoardSize("axb", s), InputError);
  EXPECT_EQ(parseBoardType("charuco"), BoardType::kCharuco);
  EXPECT_THROW(parseBoardType("circles"), InputError);
}
