#include "calib/board.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "core/errors.hpp"

namespace cp::calib {

namespace {

const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME>& dictionaries() {
  using namespace cv::aruco;
  static const std::map<std::string, PREDEFINED_DICTIONARY_NAME> names{
      {"DICT_4X4_50", DICT_4X4_50},       {"DICT_4X4_100", DICT_4X4_100},
      {"DICT_4X4_250", DICT_4X4_250},     {"DICT_4X4_1000", DICT_4X4_1000},
      {"DICT_5X5_50", DICT_5X5_50},       {"DICT_5X5_100", DICT_5X5_100},
      {"DICT_5X5_250", DICT_5X5_250},     {"DICT_5X5_1000", DICT_5X5_1000},
      {"DICT_6X6_50", DICT_6X6_50},       {"DICT_6X6_100", DICT_6X6_100},
      {"DICT_6X6_250", DICT_6X6_250},     {"DICT_6X6_1000", DICT_6X6_1000},
      {"DICT_7X7_50", DICT_7X7_50},       {"DICT_7X7_100", DICT_7X7_100},
      {"DICT_7X7_250", DICT_7X7_250},     {"DICT_7X7_1000", DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", DICT_ARUCO_ORIGINAL}};
  return names;
}

cv::Mat toGray(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat gray;
  if (image.channels() == 1) gray = image;
  else if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4) cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else return {};
  if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U);
  return gray;
}

}  // namespace

std::string BoardSpec::describe() const {
  const int mm = static_cast<int>(std::lround(square * 1000.0));
  return std::to_string(cols) + "x" + std::to_string(rows) +
         (type == BoardType::kCharuco ? " ChArUco board (inner corners, " + dictionary + "), "
                                      : " chessboard (inner corners), ") +
         std::to_string(mm) + " mm squares";
}

void parseBoardSize(const std::string& text, BoardSpec& spec, const std::string& option) {
  static const std::regex pattern(R"(^\s*(\d+)\s*[xX]\s*(\d+)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw InputError(option + ": expected COLSxROWS inner corners, e.g. 9x6 (got '" + text + "')");
  const int cols = std::stoi(m[1]);
  const int rows = std::stoi(m[2]);
  if (cols < 2 || rows < 2 || cols > 200 || rows > 200)
    throw InputError(option + ": each dimension must be 2..200 inner corners (got '" + text + "')");
  spec.cols = cols;
  spec.rows = rows;
}

BoardType parseBoardType(const std::string& text, const std::string& option) {
  if (text == "chessboard") return BoardType::kChessboard;
  if (text == "charuco") return BoardType::kCharuco;
  throw InputError(option + ": expected chessboard or charuco (got '" + text + "')");
}

struct BoardDetector::Charuco {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::CharucoBoard> board;
  cv::Ptr<cv::aruco::DetectorParameters> marker_params;
};

BoardDetector::BoardDetector(const BoardSpec& spec, const BoardDetectorParams& params)
    : spec_(spec), params_(params) {
  if (spec_.cols < 2 || spec_.rows < 2)
    throw InputError("board: needs at least 2x2 inner corners (got " + std::to_string(spec_.cols) + "x" +
                     std::to_string(spec_.rows) + ")");
  if (!(spec_.square > 0.0) || !std::isfinite(spec_.square))
    throw InputError("--square: must be > 0 metres (got " + std::to_string(spec_.square) + ")");
  if (spec_.type == BoardType::kCharuco) {
    const auto it = dictionaries().find(spec_.dictionary);
    if (it == dictionaries().end())
      throw InputError("--dictionary: unknown ArUco dictionary '" + spec_.dictionary + "' (e.g. DICT_5X5_100)");
    if (!(spec_.markerEdge() < spec_.square))
      throw InputError("--marker: the marker edge must be smaller than the square edge");
    charuco_ = std::make_unique<Charuco>();
    charuco_->dictionary = cv::aruco::getPredefinedDictionary(it->second);
    // A board of (inner + 1) squares needs one marker per white square.
    const int markers = ((spec_.cols + 1) * (spec_.rows + 1)) / 2;
    if (markers > charuco_->dictionary->bytesList.rows)
      throw InputError("--dictionary: " + spec_.dictionary + " has too few markers for a " +
                       std::to_string(spec_.cols + 1) + "x" + std::to_string(spec_.rows + 1) + "-square board");
    charuco_->board = cv::aruco::CharucoBoard::create(spec_.cols + 1, spec_.rows + 1, static_cast<float>(spec_.square),
                                                      static_cast<float>(spec_.markerEdge()), charuco_->dictionary);
    charuco_->marker_params = cv::aruco::DetectorParameters::create();
    // Marker corners only predict the chessboard corners (which carry the
    // accuracy); sub-pixel refinement of marker corners pulls them towards the
    // nearby chessboard corners on small boards and spoils the prediction.
    charuco_->marker_params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  }
}

BoardDetector::~BoardDetector() = default;

cv::Point3f BoardDetector::cornerPoint(int id) const {
  const int c = id % spec_.cols;
  const int r = id / spec_.cols;
  return {static_cast<float>((c + (charuco_ ? 1 : 0)) * spec_.square),
          static_cast<float>((r + (charuco_ ? 1 : 0)) * spec_.square), 0.0f};
}

std::optional<BoardView> BoardDetector::detect(const cv::Mat& image) const {
  const cv::Mat gray = toGray(image);
  if (gray.empty()) return std::nullopt;
  return spec_.type == BoardType::kCharuco ? detectCharuco(gray) : detectChessboard(gray);
}

void BoardDetector::refine(const cv::Mat& gray, std::vector<cv::Point2f>& points) const {
  // Smallest spacing between grid neighbours bounds the window.
  double spacing = 1e9;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    spacing = std::min(spacing, static_cast<double>(cv::norm(points[i + 1] - points[i])));
  const int half = std::clamp(static_cast<int>(0.4 * spacing), 2, params_.max_subpix_half_window);
  cv::cornerSubPix(gray, points, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, params_.subpix_max_iterations,
                                    params_.subpix_epsilon_px));
}

std::optional<BoardView> BoardDetector::detectChessboard(const cv::Mat& gray) const {
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(spec_.cols, spec_.rows);
  bool found = false;
  if (params_.chessboard_sector_based) {
    // The sector-based detector, unlike the classic one, answers quickly when
    // the board in view has another size than --board (the classic search can
    // take seconds a frame). Its own sub-pixel corners were less accurate than
    // cornerSubPix on small blurred squares (0.56 vs 0.31 px worst case in the
    // synthetic tests), so they are refined the same way.
    found = cv::findChessboardCornersSB(gray, pattern, corners, cv::CALIB_CB_NORMALIZE_IMAGE);
    if (found) refine(gray, corners);
  } else {
    found = cv::findChessboardCorners(gray, pattern, corners,
                                      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                                          cv::CALIB_CB_FAST_CHECK);
    if (found) refine(gray, corners);
  }
  if (!found || static_cast<int>(corners.size()) != spec_.cornerCount()) return std::nullopt;
  BoardView view;
  view.image_points = std::move(corners);
  for (int id = 0; id < spec_.cornerCount(); ++id) {
    view.corner_ids.push_back(id);
    view.object_points.push_back(cornerPoint(id));
  }
  return view;
}

std::optional<BoardView> BoardDetector::detectCharuco(const cv::Mat& gray) const {
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(gray, charuco_->dictionary, marker_corners, marker_ids, charuco_->marker_params, rejected);
  if (marker_ids.empty()) return std::nullopt;
  cv::aruco::refineDetectedMarkers(gray, charuco_->board, marker_corners, marker_ids, rejected);

  // Chessboard corners from the markers, refined here rather than by
  // interpolateCornersCharuco: its cornerSubPix window reaches the corners of
  // the adjacent markers and, on boards a few tens of pixels per square, pulls
  // the corner onto a marker corner (errors of several pixels). Each corner is
  // predicted by the homography of its two adjacent markers (local, so lens
  // distortion barely matters) and refined with a window that stays inside
  // the white margin between the corner and the markers.
  const auto& board = *charuco_->board;
  std::map<int, std::size_t> detected;  // board marker index -> detection
  for (std::size_t i = 0; i < marker_ids.size(); ++i)
    for (std::size_t b = 0; b < board.ids.size(); ++b)
      if (board.ids[b] == marker_ids[i]) detected[static_cast<int>(b)] = i;
  const double margin_m = 0.5 * (spec_.square - spec_.markerEdge());
  BoardView view;
  for (std::size_t id = 0; id < board.chessboardCorners.size(); ++id) {
    std::vector<cv::Point2f> obj, img;
    for (int m : board.nearestMarkerIdx[id]) {
      const auto it = detected.find(m);
      if (it == detected.end()) continue;
      for (int c = 0; c < 4; ++c) {
        const cv::Point3f& p = board.objPoints[static_cast<std::size_t>(m)][static_cast<std::size_t>(c)];
        obj.emplace_back(p.x, p.y);
        img.push_back(marker_corners[it->second][static_cast<std::size_t>(c)]);
      }
    }
    if (obj.size() < 8) continue;  // both adjacent markers, like OpenCV's minMarkers = 2
    const cv::Mat H = cv::findHomography(obj, img, 0);
    if (H.empty()) continue;
    const cv::Point3f& q = board.chessboardCorners[id];
    std::vector<cv::Point2f> in{{q.x, q.y}, {q.x + static_cast<float>(margin_m), q.y},
                                {q.x, q.y + static_cast<float>(margin_m)}};
    std::vector<cv::Point2f> out;
    cv::perspectiveTransform(in, out, H);
    const double margin_px = std::min(cv::norm(out[1] - out[0]), cv::norm(out[2] - out[0]));
    const int half = std::clamp(static_cast<int>(0.8 * margin_px), 2, params_.max_subpix_half_window);
    std::vector<cv::Point2f> corner{out[0]};
    if (corner[0].x < half || corner[0].y < half || corner[0].x >= gray.cols - half || corner[0].y >= gray.rows - half)
      continue;
    cv::cornerSubPix(gray, corner, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, params_.subpix_max_iterations,
                                      params_.subpix_epsilon_px));
    // The local homography predicts a corner to a fraction of a pixel; one that
    // wandered half the margin locked onto a marker corner instead.
    if (cv::norm(corner[0] - out[0]) > 0.5 * margin_px) continue;
    view.image_points.push_back(corner[0]);
    view.corner_ids.push_back(static_cast<int>(id));
    view.object_points.push_back(q);
  }
  if (static_cast<int>(view.corner_ids.size()) < params_.min_charuco_corners) return std::nullopt;
  if (cv::aruco::testCharucoCornersCollinear(charuco_->board, view.corner_ids)) return std::nullopt;
  return view;
}

void BoardDetector::draw(cv::Mat& bgr, const BoardView& view) const {
  if (spec_.type == BoardType::kChessboard && static_cast<int>(view.image_points.size()) == spec_.cornerCount()) {
    cv::drawChessboardCorners(bgr, cv::Size(spec_.cols, spec_.rows), view.image_points, true);
    return;
  }
  for (std::size_t i = 0; i < view.image_points.size(); ++i)
    cv::circle(bgr, view.image_points[i], 4, cv::Scalar(0, 200, 255), 2, cv::LINE_AA);
}

}  // namespace cp::calib
