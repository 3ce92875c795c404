#pragma once
// Reading YAML with errors that name the file and the key. Every loader in the
// project goes through YamlReader so a bad scene says exactly what is wrong.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "core/errors.hpp"

namespace cp {

/// Parses a YAML file; throws InputError naming the file on a missing file or
/// a syntax error. OpenCV's "%YAML:1.0" header line is accepted.
YAML::Node loadYamlFile(const std::filesystem::path& file);

/// A view of one YAML mapping that knows where it came from ("scene.yaml",
/// "tags.robot") so that every error names the file and the full key.
class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string file, std::string prefix = "");
  static YamlReader fromFile(const std::filesystem::path& file);

  bool has(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  /// "file: key.sub" — for messages.
  std::string where(const std::string& key) const;

  /// Required value; throws InputError "file: key: missing" or "... not a <type>".
  template <typename T>
  T get(const std::string& key) const {
    if (!has(key)) fail(key, "missing");
    return convert<T>(key);
  }
  /// Optional value with a default; a present but malformed value still throws.
  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    return has(key) ? convert<T>(key) : fallback;
  }
  /// Optional number that must lie in [lo, hi] (and be finite): the range
  /// is declared where the key is read, so no value outside what the code
  /// was built for gets in ("scene.yaml: sim.control_rate: must be in [1, 200] (got 1e-09)").
  double number(const std::string& key, double fallback, double lo, double hi) const;
  /// Required number in [lo, hi] ("file: key: missing" when absent).
  double number(const std::string& key, double lo, double hi) const;
  /// Required [x, y] pair, each in [lo, hi].
  std::array<double, 2> pair(const std::string& key, double lo, double hi) const;

  /// Required sub-mapping.
  YamlReader child(const std::string& key) const;
  /// Optional sub-mapping (an empty mapping when absent).
  YamlReader childOrEmpty(const std::string& key) const;
  /// Elements of a required sequence, each as a reader ("key[3]").
  std::vector<YamlReader> sequence(const std::string& key) const;

  /// A path value resolved against the directory of the file it came from.
  std::filesystem::path getPath(const std::string& key) const;

  /// Throws InputError for `key` with the given reason.
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  /// Every key of the document that no loader looked at (has/get/child) is a
  /// typo or a key this version does not know: throws InputError naming the
  /// file and the full key ("scene.yaml: planer: unknown key (did you mean
  /// 'planner'?)"). Call once, on the root reader, after every section loaded.
  void rejectUnreadKeys() const;

 private:
  /// Marks `key` of this mapping as read (shared by every reader of one document).
  void markRead(const std::string& key) const;
  std::string full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  /// Every floating-point value read (alone or in a list) must be finite:
  /// no reader of the project can be handed a NaN or an infinity, whatever
  /// range it checks afterwards (a NaN passes every `v < lo` test).
  template <typename T>
  T convert(const std::string& key) const {
    markRead(key);
    T v{};
    try {
      v = node_[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "has a value of the wrong type (" + YAML::Dump(node_[key]) + ")");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) failNotFinite(key);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (double x : v)
        if (!std::isfinite(x)) failNotFinite(key);
    }
    return v;
  }
  [[noreturn]] void failNotFinite(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::shared_ptr<std::set<std::string>> read_ = std::make_shared<std::set<std::string>>();
};

/// The name of `known` nearest to `key` (at most two edits away), or "" when
/// none is: the hint of an unknown key ("did you mean 'max_speed'?").
std::string nearestName(const std::string& key, const std::vector<std::string>& known);

/// Throws InputError "<where>: <what> must be > 0 (got v)" unless v > 0 and finite.
double requirePositive(double v, const std::string& where);

}  // namespace cp
