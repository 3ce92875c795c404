// the scene's tags: mapping (perception::loadTagLayout), fed from a YAML document
// as a string: the document is the mapping itself.
#include "fuzz_scene_section.hpp"
#include "perception/tag_layout.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cp::fuzz::fuzzSceneSection(data, size, "tags", "perception::loadTagLayout",
                                    [](const cp::YamlReader& r) { (void)cp::perception::loadTagLayout(r); });
}
