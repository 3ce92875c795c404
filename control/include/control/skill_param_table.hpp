#pragma once
// The declaration of every parameter of the pushing skill: its YAML key, type,
// default, range, unit, origin and a one-line description, each written once
// (skill_param_table.cpp). SkillParams' constructor, loadSkillParams (reading,
// unknown keys, ranges), the named controllers' presets and the table in
// control/README.md all come from it.
#include <string>
#include <vector>

#include "control/params.hpp"

namespace cp::control {

struct SkillParamDecl {
  enum class Kind { Number, Flag, Text };
  const char* key = "";
  Kind kind = Kind::Number;
  double SkillParams::*number = nullptr;     ///< Kind::Number
  bool SkillParams::*flag = nullptr;         ///< Kind::Flag
  std::string SkillParams::*text = nullptr;  ///< Kind::Text
  double default_number = 0.0;
  bool default_flag = false;
  const char* default_text = "";
  double lo = 0.0;        ///< Kind::Number: the value must lie in [lo, hi] ...
  double hi = 0.0;
  bool lo_open = false;   ///< ... or in (lo, hi] when set.
  const char* unit = "";  ///< "" for a pure number
  const char* origin = "";  ///< paper | design | ours | authors | baseline
  const char* description = "";

  /// The default as written in the table ("0.15", "pi/3", "true", "paper").
  std::string defaultText() const;
  /// The range as written in the table ("(0, 1]", "[0, pi]"; flags "true / false").
  std::string rangeText() const;
};

/// Every declaration, in the order of control/README.md's table.
const std::vector<SkillParamDecl>& skillParamDecls();
/// The declaration of `key`, or nullptr.
const SkillParamDecl* findSkillParam(const std::string& key);
/// The declared key nearest to `key` by edit distance (at most 3 edits), or "".
std::string nearestSkillParam(const std::string& key);
/// The Markdown table of every declaration (control/README.md, "Parameters").
std::string skillParamsMarkdownTable();

}  // namespace cp::control
