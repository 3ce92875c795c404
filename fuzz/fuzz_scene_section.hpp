#pragma once
// The harness of a reader of one scene.yaml section (robot:, controller:,
// tags:, ...): the input is a YAML document, the document is the section's
// mapping itself, and the reader may refuse it only with cp::InputError.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config.hpp"
#include "fuzz_common.hpp"

namespace cp::fuzz {

/// Parses `data` as YAML and runs `read(reader)` on it as scene.yaml's
/// `section`; `what` names the reader in a finding.
template <typename Read>
int fuzzSceneSection(const std::uint8_t* data, std::size_t size, const char* section, const char* what, Read&& read) {
  YAML::Node node;
  try {
    node = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;  // not YAML: loadYamlFile turns this into an InputError (fuzz_yaml_reader covers it)
  }
  // The reader itself refuses a document that is not a mapping (InputError, as in the app).
  expectOnlyInputErrors(what, [&] {
    const cp::YamlReader reader(node, "scene.yaml", section);
    read(reader);
  });
  return 0;
}

}  // namespace cp::fuzz
