// the scene's controller: mapping (control::loadSkillParams), fed from a YAML document
// as a string: the document is the mapping itself.
#include "control/params.hpp"
#include "fuzz_scene_section.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cp::fuzz::fuzzSceneSection(data, size, "controller", "control::loadSkillParams",
                                    [](const cp::YamlReader& r) { (void)cp::control::loadSkillParams(r); });
}
