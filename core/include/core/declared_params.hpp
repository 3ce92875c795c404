#pragma once
// A parameter struct's keys declared once: name, range, unit and a one-line
// description beside the member they set. Reading a YAML section and the
// docs table both come from the one declaration list (a test compares the
// table with docs/formats.md), so a default or a range is written once.
// The struct's member initialisers are the defaults.
#include <charconv>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/config.hpp"

namespace cp {

template <class Params>
struct ParamDecl {
  const char* key = "";
  double Params::*number = nullptr;  ///< the numeric member; null for a flag
  double lo = 0.0, hi = 0.0;         ///< a number must lie in [lo, hi]
  const char* unit = "";
  const char* description = "";
  bool Params::*flag = nullptr;      ///< the boolean member, when `number` is null
};

/// Each declared key of `section` (an empty reader: the defaults) over the
/// struct's defaults. Throws cp::InputError naming the file, the key and the
/// value when a number lies outside its range or a flag is not a boolean.
template <class Params>
Params readDeclared(const YamlReader& section, const std::vector<ParamDecl<Params>>& decls) {
  Params p;
  for (const ParamDecl<Params>& d : decls) {
    if (d.number)
      p.*d.number = section.number(d.key, p.*d.number, d.lo, d.hi);
    else if (d.flag)
      p.*d.flag = section.get<bool>(d.key, p.*d.flag);
  }
  return p;
}

/// A declared number as the docs write it (pi and pi/3 by name).
inline std::string declaredNumberText(double v) {
  if (v == kPi) return "pi";
  if (v == kPi / 3.0) return "pi/3";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

/// The Markdown table of every declaration: key, default, range, unit, what.
template <class Params>
std::string declaredMarkdownTable(const std::vector<ParamDecl<Params>>& decls) {
  const Params defaults;
  std::string out = "| key | default | range | unit | what |\n|---|---|---|---|---|\n";
  for (const ParamDecl<Params>& d : decls) {
    std::string def = "", range = "true / false";
    if (d.number) {
      def = declaredNumberText(defaults.*d.number);
      range = "[" + declaredNumberText(d.lo) + ", " + declaredNumberText(d.hi) + "]";
    } else if (d.flag) {
      def = defaults.*d.flag ? "true" : "false";
    }
    out += std::string("| `") + d.key + "` | " + def + " | " + range + " | " + d.unit + " | " + d.description + " |\n";
  }
  return out;
}

}  // namespace cp
