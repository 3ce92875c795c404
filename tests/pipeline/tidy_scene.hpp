#pragma once
// Scenes of rooms to tidy for the tests: the embedded scene (data/scene.yaml)
// with noisy sensing and an objects: list, written to a temporary folder,
// and a small room with a walled-in pocket.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir.hpp"

namespace cp::test {

/// A fresh folder for one test, removed when it ends (kept and printed if
/// it failed: temp_dir.hpp).
inline std::string tidyDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("cp_tidy_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  removeWhenDone(d);
  return d.string();
}

/// The embedded scene's text with absolute paths, noisy sensing and `tail`
/// (the objects: list, ...) appended; `map` replaces the room's map.
inline std::string tidySceneText(const std::string& tail, const std::string& map = "") {
  const std::string data = std::string(CP_SOURCE_DIR) + "/data/";
  std::ifstream in(data + "scene.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  auto replace = [&t](const std::string& a, const std::string& b) {
    const std::size_t p = t.find(a);
    if (p != std::string::npos) t.replace(p, a.size(), b);
  };
  replace("map: maps/room.yaml", "map: " + (map.empty() ? data + "maps/room.yaml" : map));
  replace("intrinsics: camera_overhead.yaml", "intrinsics: " + data + "camera_overhead.yaml");
  replace("sensing: vision", "sensing: noisy");
  replace("goal: [5.2, 3.9]\n", "");  // each object has its own
  return t + tail;
}

inline std::string writeTidyScene(const std::string& dir, const std::string& tail, const std::string& map = "") {
  const std::string file = dir + "/scene.yaml";
  std::ofstream(file) << tidySceneText(tail, map);
  return file;
}

/// A 4 x 3 m room (0.05 m cells) whose pocket of walls, 0.1 m thick, holds
/// the square 2.7..3.3 x 1.2..1.8 m closed on every side. Returns the map YAML.
inline std::string writePocketMap(const std::string& dir) {
  const int w = 80, h = 60;
  std::ofstream pgm(dir + "/pocket.pgm", std::ios::binary);
  pgm << "P5\n" << w << " " << h << "\n255\n";
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const double x = (col + 0.5) * 0.05, y = (h - 1 - row + 0.5) * 0.05;  // row 0 is the top
      const bool outer = x > 2.6 && x < 3.4 && y > 1.1 && y < 1.9;
      const bool inner = x > 2.7 && x < 3.3 && y > 1.2 && y < 1.8;
      pgm.put(static_cast<char>(outer && !inner ? 0 : 254));
    }
  const std::string yaml = dir + "/pocket.yaml";
  std::ofstream(yaml) << "image: pocket.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml;
}

/// Three objects with goals in the embedded room (robot at (0.38, 1.0)).
inline const char* kThreeObjects = R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.3, 1.0]}
  - {tag: 2, name: tin, object: small_cylinder, start: [1.0, 2.6], goal: [1.0, 3.4]}
  - {tag: 3, name: cube, object: large_box, start: [4.2, 3.0], goal: [5.2, 3.9]}
)";

/// Three objects with goals for the camera in the loop (`--sensing vision`):
/// each tag (0.16 m) fits on its object's top, and the pushes are short
/// (0.7-0.9 m, the robot's travel between them under 2 m).
inline const char* kVisionObjects = R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.0, 1.0]}
  - {tag: 2, name: cushion, object: round_cushion, start: [1.0, 2.6], goal: [1.0, 3.4]}
  - {tag: 3, name: crate, object: large_box, start: [2.0, 3.0], goal: [2.7, 3.0]}
)";

/// The pocket room: a box to deliver, and a tin walled in.
inline const char* kPocketObjects = R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.2, 1.5], goal: [1.8, 2.3]}
  - {tag: 2, name: walled_in_tin, object: small_cylinder, start: [3.0, 1.5], goal: [3.0, 0.5]}
)";

}  // namespace cp::test
