// the scene's controller: mapping (control::loadSkillParams), fed from a YAML document
// as a string: the document is the mapping itself.
#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "fuzz_common.hpp"
#include "control/params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node node;
  try {
    node = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;  // not YAML: loadYamlFile turns this into an InputError (fuzz_yaml_reader covers it)
  }
  // The reader itself refuses a document that is not a mapping (InputError, as in the app).
  cp::fuzz::expectOnlyInputErrors("control::loadSkillParams", [&] {
    const cp::YamlReader reader(node, "scene.yaml", "controller");
    (void)cp::control::loadSkillParams(reader);
  });
  return 0;
}
