#include "core/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace cp {

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // OpenCV FileStorage writes a non-standard "%YAML:1.0" directive.
  if (text.rfind("%YAML:", 0) == 0) text = text.substr(text.find('\n') + 1);
  if (text.rfind("---", 0) == 0) text = text.substr(text.find('\n') + 1);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": malformed YAML at line " + std::to_string(e.mark.line + 1) +
                     ": " + e.msg);
  }
}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(file_ + ": " + (prefix_.empty() ? std::string("document") : prefix_) +
                     ": expected a mapping");
}

YamlReader YamlReader::fromFile(const std::filesystem::path& file) {
  return YamlReader(loadYamlFile(file), file.string());
}

bool YamlReader::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

std::string YamlReader::where(const std::string& key) const {
  return file_ + ": " + (prefix_.empty() ? key : prefix_ + "." + key);
}

void YamlReader::fail(const std::string& key, const std::string& reason) const {
  throw InputError(where(key) + ": " + reason);
}

YamlReader YamlReader::child(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
  if (!node_[key].IsMap()) fail(key, "expected a mapping");
  return YamlReader(node_[key], file_, prefix_.empty() ? key : prefix_ + "." + key);
}

YamlReader YamlReader::childOrEmpty(const std::string& key) const {
  if (!has(key)) return YamlReader(YAML::Node(YAML::NodeType::Map), file_, prefix_.empty() ? key : prefix_ + "." + key);
  return child(key);
}

std::vector<YamlReader> YamlReader::sequence(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
  if (!node_[key].IsSequence()) fail(key, "expected a list");
  std::vector<YamlReader> out;
  const std::string base = prefix_.empty() ? key : prefix_ + "." + key;
  for (std::size_t i = 0; i < node_[key].size(); ++i)
    out.emplace_back(node_[key][i], file_, base + "[" + std::to_string(i) + "]");
  return out;
}

std::filesystem::path YamlReader::getPath(const std::string& key) const {
  std::filesystem::path p = get<std::string>(key);
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return p.lexically_normal();
}

double requirePositive(double v, const std::string& where) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << where << " must be > 0 (got " << v << ")";
    throw InputError(os.str());
  }
  return v;
}

}  // namespace cp
