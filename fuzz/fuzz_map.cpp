// planning's map reader: a map_server YAML and its image. The input is the
// YAML, a line "---image---", then the image bytes (written as m.pgm, the
// name the seeds' YAML uses; without the separator the YAML goes alone).
#include <string_view>

#include "fuzz_common.hpp"
#include "planning/map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  static constexpr std::string_view kSeparator = "\n---image---\n";
  const auto sep = in.find(kSeparator);
  cp::fuzz::writeScratch("m.pgm", sep == std::string_view::npos ? std::string_view() : in.substr(sep + kSeparator.size()));
  const auto yaml = cp::fuzz::writeScratch("map.yaml", in.substr(0, sep));
  cp::fuzz::expectOnlyInputErrors("planning::loadMap", [&] {
    const cp::OccupancyGrid grid = cp::planning::loadMap(yaml);
    if (grid.width <= 0 || grid.height <= 0 || grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height ||
        !(grid.resolution > 0)) {
      std::fprintf(stderr, "FINDING: accepted an inconsistent %dx%d grid\n", grid.width, grid.height);
      std::abort();
    }
  });
  return 0;
}
