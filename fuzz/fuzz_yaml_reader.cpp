// core's YamlReader on any file: parsing (with OpenCV's %YAML:1.0 header)
// and every typed accessor on every key, recursively. Refusals must be
// cp::InputError naming the file.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "fuzz_common.hpp"

namespace {

void walk(const cp::YamlReader& r, int depth) {
  if (depth > 8 || !r.node().IsMap()) return;
  for (const auto& kv : r.node()) {
    std::string key;
    try {
      key = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      continue;  // a non-scalar key: no reader is ever asked for it
    }
    cp::fuzz::expectOnlyInputErrors("get<double>", [&] { (void)r.get<double>(key); });
    cp::fuzz::expectOnlyInputErrors("get<int>", [&] { (void)r.get<int>(key, 0); });
    cp::fuzz::expectOnlyInputErrors("get<bool>", [&] { (void)r.get<bool>(key); });
    cp::fuzz::expectOnlyInputErrors("get<string>", [&] { (void)r.get<std::string>(key); });
    cp::fuzz::expectOnlyInputErrors("get<vector<double>>", [&] { (void)r.get<std::vector<double>>(key); });
    cp::fuzz::expectOnlyInputErrors("getPath", [&] { (void)r.getPath(key); });
    cp::fuzz::expectOnlyInputErrors("child", [&] { walk(r.child(key), depth + 1); });
    cp::fuzz::expectOnlyInputErrors("sequence", [&] {
      for (const auto& e : r.sequence(key)) walk(e, depth + 1);
    });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cp::fuzz::writeScratch("input.yaml", {reinterpret_cast<const char*>(data), size});
  cp::fuzz::expectOnlyInputErrors("YamlReader::fromFile", [&] { walk(cp::YamlReader::fromFile(file), 0); });
  return 0;
}
