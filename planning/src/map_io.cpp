#include "planning/map_io.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>
#include <utility>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/errors.hpp"

namespace cp::planning {

namespace {

/// Caps on a map: the largest shipped map (warehouse) is 800 x 700 cells;
/// 16384 px a side and 64 M cells (the clearance field then takes ~256 MB)
/// leave room for real buildings while a lying header cannot exhaust memory.
constexpr int kMaxMapSide = 16384;
constexpr long long kMaxMapCells = 64LL << 20;
/// Resolution in metres per pixel: 0.1 mm .. 10 m; origin coordinates within 1000 km.
constexpr double kMinResolution = 1e-4, kMaxResolution = 10.0, kMaxOriginAbs = 1e6;

/// The size a PGM (P2/P5) or PNG declares in its header, read before the
/// image is decoded: nullopt for other formats (OpenCV's own pixel cap and
/// the check after decoding apply to those).
std::optional<std::pair<long long, long long>> peekImageSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[24] = {};
  in.read(head, sizeof head);
  const std::streamsize got = in.gcount();
  if (got >= 24 && static_cast<unsigned char>(head[0]) == 0x89 && std::string_view(head + 1, 3) == "PNG" &&
      std::string_view(head + 12, 4) == "IHDR") {
    const auto be32 = [&](int at) {
      long long v = 0;
      for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(head[at + i]);
      return v;
    };
    return std::make_pair(be32(16), be32(20));
  }
  if (got >= 2 && head[0] == 'P' && (head[1] == '2' || head[1] == '5')) {
    in.clear();
    in.seekg(2);
    long long dims[2] = {0, 0};
    for (long long& d : dims) {
      // Whitespace and '#' comments may precede each number.
      for (int c = in.peek(); in && (std::isspace(c) || c == '#'); c = in.peek()) {
        if (c == '#') in.ignore(1 << 16, '\n');
        else in.get();
      }
      std::string digits;
      while (in && std::isdigit(in.peek()) && digits.size() < 12) digits.push_back(static_cast<char>(in.get()));
      if (digits.empty()) return std::nullopt;  // malformed: the decoder will say so
      d = std::stoll(digits);
    }
    return std::make_pair(dims[0], dims[1]);
  }
  return std::nullopt;
}

void checkMapSize(const YamlReader& yaml, long long w, long long h, const std::string& what) {
  if (w < 1 || h < 1 || w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells)
    yaml.fail("image", what + " is " + std::to_string(w) + "x" + std::to_string(h) + " pixels; at most " +
                           std::to_string(kMaxMapSide) + " a side and " + std::to_string(kMaxMapCells) +
                           " pixels are accepted");
}

/// `negate` appears as 0/1 in most maps and as true/false in some.
bool readNegate(const YamlReader& yaml) {
  if (!yaml.has("negate")) yaml.fail("negate", "missing");
  const YAML::Node& n = yaml.node()["negate"];
  bool as_bool = false;
  if (YAML::convert<bool>::decode(n, as_bool)) return as_bool;
  int as_int = 0;
  if (YAML::convert<int>::decode(n, as_int) && (as_int == 0 || as_int == 1)) return as_int == 1;
  yaml.fail("negate", "must be 0 or 1 (got " + YAML::Dump(n) + ")");
}

double readProbability(const YamlReader& yaml, const std::string& key) {
  const double v = yaml.get<double>(key);
  if (!(v >= 0.0 && v <= 1.0)) yaml.fail(key, "must lie in [0, 1] (got " + std::to_string(v) + ")");
  return v;
}

Pose2 readOrigin(const YamlReader& yaml) {
  const auto v = yaml.get<std::vector<double>>("origin");
  if (v.size() != 3) yaml.fail("origin", "must be [x, y, yaw] (got " + std::to_string(v.size()) + " values)");
  for (double x : v)
    if (!std::isfinite(x)) yaml.fail("origin", "has a non-finite value");
  if (std::abs(v[0]) > kMaxOriginAbs || std::abs(v[1]) > kMaxOriginAbs)
    yaml.fail("origin", "x and y must lie within +-" + std::to_string(kMaxOriginAbs) + " m");
  return Pose2{v[0], v[1], v[2]};
}

/// The image as 8-bit grey, whatever its depth or channel count.
cv::Mat readGrey(const YamlReader& yaml, const std::filesystem::path& image_path) {
  if (!std::filesystem::is_regular_file(image_path))
    yaml.fail("image", "file not found: " + image_path.string());
  if (const auto size = peekImageSize(image_path)) checkMapSize(yaml, size->first, size->second, image_path.string());
  cv::Mat img;
  try {
    img = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {  // OpenCV's own limits (e.g. > 2^30 pixels in a format not peeked)
    yaml.fail("image", "cannot decode " + image_path.string() + ": " + e.what());
  }
  if (img.empty()) yaml.fail("image", "cannot decode " + image_path.string());
  if (img.dims != 2) yaml.fail("image", "not a 2-D image: " + image_path.string());
  checkMapSize(yaml, img.cols, img.rows, image_path.string());
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  if (img.depth() != CV_8U) yaml.fail("image", "unsupported pixel depth in " + image_path.string());
  if (img.channels() == 4) cv::cvtColor(img, img, cv::COLOR_BGRA2GRAY);
  else if (img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
  else if (img.channels() == 2) {
    std::vector<cv::Mat> planes;
    cv::split(img, planes);
    img = planes[0];
  }
  return img;
}

}  // namespace

cp::OccupancyGrid loadMap(const std::filesystem::path& map_yaml) {
  const YamlReader yaml = YamlReader::fromFile(map_yaml);
  const std::filesystem::path image_path = yaml.getPath("image");
  const double resolution = yaml.get<double>("resolution");
  if (!(resolution >= kMinResolution && resolution <= kMaxResolution))  // also refuses NaN
    yaml.fail("resolution", "must lie in [" + std::to_string(kMinResolution) + ", " + std::to_string(kMaxResolution) +
                                "] m/pixel (got " + std::to_string(resolution) + ")");
  const Pose2 origin = readOrigin(yaml);
  const double occupied = readProbability(yaml, "occupied_thresh");
  const double free = readProbability(yaml, "free_thresh");
  if (free > occupied)
    yaml.fail("free_thresh", "must not exceed occupied_thresh (" + std::to_string(free) + " > " +
                                 std::to_string(occupied) + ")");
  const bool negate = readNegate(yaml);
  const std::string mode = yaml.get<std::string>("mode", "trinary");
  if (mode != "trinary" && mode != "scale")
    yaml.fail("mode", "must be trinary or scale (got " + mode + ")");

  const cv::Mat img = readGrey(yaml, image_path);
  OccupancyGrid grid;
  grid.width = img.cols;
  grid.height = img.rows;
  grid.resolution = resolution;
  grid.origin = origin;
  grid.cells.resize(static_cast<std::size_t>(grid.width) * grid.height);
  for (int row = 0; row < img.rows; ++row) {
    const std::uint8_t* px = img.ptr<std::uint8_t>(row);
    const int cy = img.rows - 1 - row;  // image row 0 is the top, grid row 0 the bottom
    for (int cx = 0; cx < img.cols; ++cx) {
      const double p = negate ? px[cx] / 255.0 : (255.0 - px[cx]) / 255.0;
      std::uint8_t cell = 255;
      if (p > occupied) cell = 1;
      else if (p < free) cell = 0;
      grid.cells[static_cast<std::size_t>(cy) * grid.width + cx] = cell;
    }
  }
  return grid;
}

void saveMap(const cp::OccupancyGrid& grid, const std::filesystem::path& map_yaml) {
  cv::Mat img(grid.height, grid.width, CV_8UC1);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const std::uint8_t c = grid.at(cx, cy);
      img.at<std::uint8_t>(grid.height - 1 - cy, cx) = c == 0 ? 254 : (c == 1 ? 0 : 205);
    }
  std::filesystem::path pgm = map_yaml;
  pgm.replace_extension(".pgm");
  if (!cv::imwrite(pgm.string(), img)) throw InputError("cannot write map image " + pgm.string());
  std::ofstream out(map_yaml);
  if (!out) throw InputError("cannot write map file " + map_yaml.string());
  out << "image: " << pgm.filename().string() << "\n"
      << "resolution: " << grid.resolution << "\n"
      << "origin: [" << grid.origin.x << ", " << grid.origin.y << ", " << grid.origin.yaw << "]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

}  // namespace cp::planning
