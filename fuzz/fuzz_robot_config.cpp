// the scene's robot: mapping (robot_io::loadRobotConfig), fed from a YAML document
// as a string: the document is the mapping itself.
#include "fuzz_scene_section.hpp"
#include "robot_io/robot_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cp::fuzz::fuzzSceneSection(data, size, "robot", "robot_io::loadRobotConfig",
                                    [](const cp::YamlReader& r) { (void)cp::robot_io::loadRobotConfig(r); });
}
