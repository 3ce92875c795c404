#pragma once
// Calibration boards (chessboard, ChArUco) and their detection in an image.
// Both kinds produce the same BoardView (3-D board points on z = 0 paired with
// sub-pixel image points), so calibration, coverage and view selection never
// need to know which board was used.
#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cp::calib {

enum class BoardType { kChessboard, kCharuco };

struct BoardSpec {
  BoardType type = BoardType::kChessboard;
  /// Inner corners along the board's x (columns) and y (rows), for both kinds:
  /// a ChArUco board with 9x6 inner corners has 10x7 squares.
  int cols = 9;
  int rows = 6;
  /// Square edge, metres.
  double square = 0.025;
  /// ChArUco only: marker edge, metres; <= 0 means 0.75 * square.
  double marker = 0.0;
  /// ChArUco only: the ArUco dictionary, by its OpenCV name.
  std::string dictionary = "DICT_5X5_100";

  int cornerCount() const { return cols * rows; }
  double markerEdge() const { return marker > 0.0 ? marker : 0.75 * square; }
  /// "9x6 chessboard, 25 mm squares" — for messages.
  std::string describe() const;
};

/// Parses "COLSxROWS" (inner corners), e.g. "9x6"; throws InputError naming
/// `option` and the value.
void parseBoardSize(const std::string& text, BoardSpec& spec, const std::string& option = "--board");
/// Parses "chessboard" | "charuco"; throws InputError naming `option`.
BoardType parseBoardType(const std::string& text, const std::string& option = "--board-type");

/// One board seen in one image.
struct BoardView {
  std::vector<cv::Point3f> object_points;  // board frame, metres, z = 0
  std::vector<cv::Point2f> image_points;   // pixels, sub-pixel
  std::vector<int> corner_ids;             // row-major inner-corner index
  std::string source;                      // file name or "frame 17"
};

struct BoardDetectorParams {
  /// Chessboard: OpenCV's sector-based detector (findChessboardCornersSB,
  /// sub-pixel by construction) instead of findChessboardCorners + cornerSubPix.
  bool chessboard_sector_based = true;
  /// ChArUco: fewest interpolated corners for a usable view (fewer constrain
  /// the homography too weakly and are often collinear).
  int min_charuco_corners = 8;
  /// Upper bound of the cornerSubPix half-window, pixels. The window actually
  /// used stays clear of the neighbouring features: 40 % of the corner spacing
  /// (classic chessboard), 80 % of the white margin around a ChArUco corner.
  int max_subpix_half_window = 11;
  /// cornerSubPix stop criteria.
  int subpix_max_iterations = 50;
  double subpix_epsilon_px = 1e-3;
};

class BoardDetector {
 public:
  /// Throws InputError on an unknown dictionary or a degenerate board.
  explicit BoardDetector(const BoardSpec& spec, const BoardDetectorParams& params = {});
  ~BoardDetector();
  BoardDetector(const BoardDetector&) = delete;
  BoardDetector& operator=(const BoardDetector&) = delete;

  /// The board's corners in `image` (gray or BGR, 8 bit), or nothing.
  std::optional<BoardView> detect(const cv::Mat& image) const;

  /// Draws a detection (corners and ids) onto a BGR image.
  void draw(cv::Mat& bgr, const BoardView& view) const;

  const BoardSpec& spec() const { return spec_; }
  /// Board-frame position of inner corner `id` (row-major).
  cv::Point3f cornerPoint(int id) const;

 private:
  std::optional<BoardView> detectChessboard(const cv::Mat& gray) const;
  std::optional<BoardView> detectCharuco(const cv::Mat& gray) const;
  void refine(const cv::Mat& gray, std::vector<cv::Point2f>& points) const;

  struct Charuco;
  BoardSpec spec_;
  BoardDetectorParams params_;
  std::unique_ptr<Charuco> charuco_;  // ChArUco state, hidden from users
};

}  // namespace cp::calib
