#include "core/config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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
  markRead(key);
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

void YamlReader::markRead(const std::string& key) const { read_->insert(full(key)); }

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearestName(const std::string& key, const std::vector<std::string>& known) {
  std::string hint;
  std::size_t best = 3;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(key, k);
    if (d < best) best = d, hint = k;
  }
  return hint;
}

void YamlReader::rejectUnreadKeys() const {
  // Walks the mappings depth first; lists are entered element by element
  // ("tags.anchors[0].x"). A key counts as read when a loader asked for it;
  // the first key nobody asked for is reported, with the nearest known key
  // of the same level as a hint.
  const std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& n,
                                                                              const std::string& base) {
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) walk(n[i], base + "[" + std::to_string(i) + "]");
      return;
    }
    if (!n.IsMap()) return;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) throw InputError(file_ + ": " + (base.empty() ? "document" : base) + ": keys must be plain names");
      const std::string key = kv.first.as<std::string>();
      const std::string name = base.empty() ? key : base + "." + key;
      if (!read_->count(name)) {
        std::vector<std::string> level_keys;
        const std::string level = base.empty() ? "" : base + ".";
        for (const std::string& r : *read_) {
          if (r.rfind(level, 0) != 0) continue;
          const std::string rest = r.substr(level.size());
          if (rest.empty() || rest.find_first_of(".[") != std::string::npos) continue;
          level_keys.push_back(rest);
        }
        const std::string hint = nearestName(key, level_keys);
        throw InputError(file_ + ": " + name + ": unknown key" +
                         (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)"));
      }
      walk(kv.second, name);
    }
  };
  walk(node_, prefix_);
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
  YamlReader c(node_[key], file_, full(key));
  c.read_ = read_;
  return c;
}

YamlReader YamlReader::childOrEmpty(const std::string& key) const {
  if (!has(key)) {
    YamlReader c(YAML::Node(YAML::NodeType::Map), file_, full(key));
    c.read_ = read_;
    return c;
  }
  return child(key);
}

std::vector<YamlReader> YamlReader::sequence(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
  if (!node_[key].IsSequence()) fail(key, "expected a list");
  std::vector<YamlReader> out;
  const std::string base = prefix_.empty() ? key : prefix_ + "." + key;
  for (std::size_t i = 0; i < node_[key].size(); ++i) {
    out.emplace_back(node_[key][i], file_, base + "[" + std::to_string(i) + "]");
    out.back().read_ = read_;
  }
  return out;
}

std::filesystem::path YamlReader::getPath(const std::string& key) const {
  std::filesystem::path p = get<std::string>(key);
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return p.lexically_normal();
}

double YamlReader::number(const std::string& key, double fallback, double lo, double hi) const {
  const double v = get<double>(key, fallback);
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "] (got " << v << ")";
    fail(key, os.str());
  }
  return v;
}

double YamlReader::number(const std::string& key, double lo, double hi) const {
  if (!has(key)) fail(key, "missing");
  return number(key, 0.0, lo, hi);
}

std::array<double, 2> YamlReader::pair(const std::string& key, double lo, double hi) const {
  const auto v = get<std::vector<double>>(key);
  if (v.size() != 2) fail(key, "expected [x, y]");
  for (double x : v)
    if (x < lo || x > hi) {
      std::ostringstream os;
      os << "must hold numbers in [" << lo << ", " << hi << "] (got " << x << ")";
      fail(key, os.str());
    }
  return {v[0], v[1]};
}

void YamlReader::failNotFinite(const std::string& key) const {
  std::string text = YAML::Dump(node_[key]);
  fail(key, "must be a finite number (got " + text + ")");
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
