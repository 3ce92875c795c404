#pragma once
// Writing an object set in the format loadObjectSet reads (data/objects.yaml,
// docs/formats.md), so that a set drawn in code (random objects) can be
// given back with eval --objects-file and reproduce the same trials.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/object_set.hpp"

namespace cp::sim {

/// The set as objects.yaml text. `header` (may be empty) becomes comment
/// lines at the top. Every number is written in its shortest form that reads
/// back as the same double, so loadObjectSet gives back each spec field for
/// field, bit for bit. A polygon part that makeBoxPart(size, centre) rebuilds
/// exactly is written as `box: {size, centre}`, any other as its vertices;
/// the support spacing is always written.
std::string objectSetYaml(const std::vector<ObjectSpec>& objects, const std::string& header = "");

/// Writes objectSetYaml(objects, header) to `file` atomically
/// (core::writeFileAtomically; InputError naming the file when it fails).
void writeObjectSet(const std::vector<ObjectSpec>& objects, const std::filesystem::path& file,
                    const std::string& header = "");

}  // namespace cp::sim
