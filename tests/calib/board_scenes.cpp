#include "board_scenes.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>

#include <array>
#include <map>
#include <string>

namespace cp::calib::test {

const CameraIntrinsics& trueCamera() {
  static const CameraIntrinsics c = [] {
    CameraIntrinsics k;
    k.width = 640;
    k.height = 480;
    k.K = {610.0, 0.0, 326.0, 0.0, 606.0, 237.0, 0.0, 0.0, 1.0};
    k.D = {-0.22, 0.06, 0.0008, -0.0006, 0.0};
    return k;
  }();
  return c;
}

const SyntheticCamera& trueRenderer() {
  static const SyntheticCamera r(trueCamera(), 3);
  return r;
}

std::vector<Eigen::Isometry3d> boardPoses(const BoardSpec& spec, bool spread) {
  const double off = spec.type == BoardType::kCharuco ? spec.square : 0.0;
  const Eigen::Vector3d centre(off + 0.5 * (spec.cols - 1) * spec.square, off + 0.5 * (spec.rows - 1) * spec.square,
                               0.0);
  // (u, v, depth, roll, pitch, yaw): centres on a 3x3 grid plus close-ups,
  // tilted both ways about both axes so focal length and distortion separate.
  struct P { double u, v, d, roll, pitch, yaw; };
  const std::array<P, 14> spread_poses{{{320, 240, 0.55, 0.0, 0.0, 0.0},
                                        {185, 140, 0.60, 0.35, -0.30, 0.10},
                                        {455, 140, 0.60, 0.35, 0.30, -0.10},
                                        {185, 340, 0.60, -0.35, -0.30, -0.05},
                                        {455, 340, 0.60, -0.35, 0.30, 0.05},
                                        {320, 125, 0.62, 0.45, 0.0, 0.0},
                                        {320, 355, 0.62, -0.45, 0.0, 0.0},
                                        {170, 240, 0.60, 0.0, -0.50, 0.0},
                                        {470, 240, 0.60, 0.0, 0.50, 0.0},
                                        {320, 240, 0.42, 0.20, 0.20, 0.30},
                                        {300, 230, 0.75, -0.25, 0.35, -0.40},
                                        {340, 250, 0.50, 0.30, -0.40, 0.20},
                                        {200, 200, 0.70, 0.10, -0.20, 0.60},
                                        {440, 290, 0.70, -0.10, 0.20, -0.60}}};
  const std::array<P, 8> centred_poses{{{320, 240, 1.1, 0.0, 0.0, 0.0},
                                        {320, 240, 1.1, 0.3, 0.0, 0.0},
                                        {320, 240, 1.1, -0.3, 0.0, 0.0},
                                        {320, 240, 1.1, 0.0, 0.3, 0.0},
                                        {320, 240, 1.1, 0.0, -0.3, 0.0},
                                        {320, 240, 1.1, 0.2, 0.2, 0.3},
                                        {320, 240, 1.0, -0.2, 0.2, -0.3},
                                        {320, 240, 1.2, 0.2, -0.2, 0.5}}};
  std::vector<Eigen::Isometry3d> out;
  auto add = [&](const P& p) {
    out.push_back(poseLookingAt(trueCamera(), centre, p.u, p.v, p.d, p.roll, p.pitch, p.yaw));
  };
  if (spread)
    for (const auto& p : spread_poses) add(p);
  else
    for (const auto& p : centred_poses) add(p);
  return out;
}

cv::Mat renderBoard(const BoardSpec& spec, const Eigen::Isometry3d& T, unsigned seed) {
  RenderOptions opt;
  opt.blur_sigma_px = 0.6;
  opt.noise_sigma = 2.0;
  opt.seed = seed;
  if (spec.type == BoardType::kChessboard)
    return trueRenderer().render(T, chessboardAlbedo(spec.cols, spec.rows, spec.square), opt);
  // ChArUco: OpenCV's own drawing, whose pixel (u, v) covers board metres
  // [u, u+1) / ppm: the board frame starts at the drawing's top-left corner.
  static std::map<std::string, cv::Mat> drawings;
  const double ppm = 80.0 / spec.square;  // 80 drawing pixels per square
  const std::string key = spec.describe();
  if (!drawings.count(key)) {
    auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100);
    auto board = cv::aruco::CharucoBoard::create(spec.cols + 1, spec.rows + 1, static_cast<float>(spec.square),
                                                 static_cast<float>(spec.markerEdge()), dict);
    cv::Mat img;
    board->draw(cv::Size((spec.cols + 1) * 80, (spec.rows + 1) * 80), img, 0, 1);
    drawings[key] = img;
  }
  return trueRenderer().render(T, imageAlbedo(drawings[key], ppm, spec.square), opt);
}

}  // namespace cp::calib::test
