#pragma once
// A parameter struct's keys declared once: name, range, unit and a one-line
// description beside the member they set. Reading a YAML section (unknown
// keys refused with the nearest declared one as a hint, values outside
// their range refused naming file, key and value) and the docs table both
// come from the one declaration list (a test compares the table with
// docs/formats.md), so a default or a range is written once. The struct's
// member initialisers are the defaults.
#include <array>
#include <charconv>
#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/angles.hpp"
#include "core/config.hpp"

namespace cp {

template <class Params>
struct ParamDecl {
  /// The member a key sets: a number (double, float, int, unsigned,
  /// uint64), a flag, a string (one of `choices`) or a triple of numbers
  /// (a BGR colour), each in [lo, hi].
  using Member = std::variant<double Params::*, float Params::*, int Params::*, unsigned Params::*,
                              std::uint64_t Params::*, bool Params::*, std::string Params::*,
                              std::array<double, 3> Params::*>;
  const char* key = "";
  Member member{};
  double lo = 0.0, hi = 0.0;  ///< a number must lie in [lo, hi] ((lo, hi] with open_lo)
  const char* unit = "";
  const char* description = "";
  /// A string's allowed values (null: any). A pointer to a list that lives
  /// as long as the declarations (GCC 12 fails on a list member here).
  const std::vector<std::string>* choices = nullptr;
  bool open_lo = false;                ///< lo itself is refused (a timeout of 0 s)
};

/// A declared number as the docs write it (pi and pi/3 by name; a float
/// member's default as the float it is: 0.8, not 0.800000011920929).
inline std::string declaredNumberText(double v) {
  if (v == kPi) return "pi";
  if (v == kPi / 3.0) return "pi/3";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}
inline std::string declaredNumberText(float v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

namespace declared_detail {

template <class T>
constexpr bool kIsNumber = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

inline std::string joined(const std::vector<std::string>& names, const char* sep) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : sep) + n;
  return out;
}

/// Why `v` does not fit the declaration's range ("must be in (0, 5] s (got 0)";
/// "" when it fits; NaN never does).
template <class Params>
std::string rangeViolation(const ParamDecl<Params>& d, double v) {
  if (v >= d.lo && v <= d.hi && !(d.open_lo && v == d.lo)) return "";
  return "must be in " + std::string(d.open_lo ? "(" : "[") + declaredNumberText(d.lo) + ", " +
         declaredNumberText(d.hi) + "]" + (*d.unit ? std::string(" ") + d.unit : std::string()) + " (got " +
         declaredNumberText(v) + ")";
}

template <class Params>
std::string choiceViolation(const ParamDecl<Params>& d, const std::string& v) {
  if (!d.choices) return "";
  for (const std::string& c : *d.choices)
    if (c == v) return "";
  return "must be one of " + joined(*d.choices, ", ") + " (got '" + v + "')";
}

/// The member of `p`, through a call GCC does not inline: inlined into a
/// struct of one int, the alternatives of the member variant that a
/// declaration of that struct never holds (a double, a triple) look like
/// reads past its end to -Warray-bounds.
template <class Object, class T, class Params>
[[gnu::noinline]] auto& memberOf(Object& p, T Params::*member) {
  return p.*member;
}

template <class Params>
void readOne(const YamlReader& section, const ParamDecl<Params>& d, Params& p) {
  std::visit(
      [&](auto member) {
        using T = std::remove_cv_t<std::remove_reference_t<decltype(p.*member)>>;
        if (!member || !section.has(d.key)) return;
        if constexpr (kIsNumber<T>) {
          // Integers are read as integers (2.5 for a count is refused).
          const double v = std::is_floating_point_v<T> ? section.get<double>(d.key)
                                                       : static_cast<double>(section.get<T>(d.key));
          if (const std::string why = rangeViolation(d, v); !why.empty()) section.fail(d.key, why);
          memberOf(p, member) = static_cast<T>(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          memberOf(p, member) = section.get<bool>(d.key);
        } else if constexpr (std::is_same_v<T, std::string>) {
          const std::string v = section.get<std::string>(d.key);
          if (const std::string why = choiceViolation(d, v); !why.empty()) section.fail(d.key, why);
          memberOf(p, member) = v;
        } else {
          const auto v = section.get<std::vector<double>>(d.key);
          if (v.size() != 3) section.fail(d.key, "must be a list of 3 numbers");
          for (std::size_t i = 0; i < 3; ++i) {
            if (const std::string why = rangeViolation(d, v[i]); !why.empty()) section.fail(d.key, why);
            memberOf(p, member)[i] = v[i];
          }
        }
      },
      d.member);
}

}  // namespace declared_detail

/// Throws cp::InputError naming the file and the key for a key of `section`
/// no declaration has, with the nearest declared key as a hint
/// ("scene.yaml: planner.time_limt: unknown key (did you mean 'time_limit'?)")
/// or, when none is near, every declared key.
template <class Params>
void rejectUndeclaredKeys(const YamlReader& section, const std::vector<ParamDecl<Params>>& decls) {
  const YAML::Node& n = section.node();
  if (!n || !n.IsMap()) return;
  std::vector<std::string> known;
  for (const ParamDecl<Params>& d : decls) known.emplace_back(d.key);
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    bool found = false;
    for (const std::string& k : known) found = found || k == key;
    if (found) continue;
    // A near miss names the key meant; anything else lists the section's keys.
    const std::string hint = nearestName(key, known);
    section.fail(key, "unknown key" + (hint.empty() ? " (the keys: " + declared_detail::joined(known, ", ") + ")"
                                                    : " (did you mean '" + hint + "'?)"));
  }
}

/// The declared keys of a section that holds other keys too (read by other
/// loaders, checked by the scene's rejectUnreadKeys): `robot.max_speed`
/// beside `robot.radius`.
template <class Params>
Params readDeclaredKeys(const YamlReader& section, const std::vector<ParamDecl<Params>>& decls, Params start) {
  for (const ParamDecl<Params>& d : decls) declared_detail::readOne(section, d, start);
  return start;
}

/// Each declared key of `section` over `start` (the struct's defaults unless
/// given). Throws cp::InputError naming the file, the key and the value for
/// an undeclared key, a number outside its range, a flag that is not a
/// boolean or a string that is not one of its choices.
template <class Params>
Params readDeclared(const YamlReader& section, const std::vector<ParamDecl<Params>>& decls, Params start = Params{}) {
  rejectUndeclaredKeys(section, decls);
  return readDeclaredKeys(section, decls, start);
}

/// A struct built in code (not read) checked against the same declarations:
/// throws cp::InputError "<section>.<key>: must be in [lo, hi] (got v)" for
/// the first number outside its range or string not among its choices.
template <class Params>
void checkDeclared(const Params& p, const std::vector<ParamDecl<Params>>& decls, const std::string& section) {
  for (const ParamDecl<Params>& d : decls) {
    std::string why;
    std::visit(
        [&](auto member) {
          using T = std::remove_cv_t<std::remove_reference_t<decltype(p.*member)>>;
          if (!member) return;
          if constexpr (declared_detail::kIsNumber<T>)
            why = declared_detail::rangeViolation(d, static_cast<double>(declared_detail::memberOf(p, member)));
          else if constexpr (std::is_same_v<T, std::string>)
            why = declared_detail::choiceViolation(d, declared_detail::memberOf(p, member));
          else if constexpr (std::is_same_v<T, std::array<double, 3>>)
            for (double v : declared_detail::memberOf(p, member))
              if (why.empty()) why = declared_detail::rangeViolation(d, v);
        },
        d.member);
    if (!why.empty()) throw InputError(section + "." + d.key + ": " + why);
  }
}

/// The header of a declarations table.
inline const char* declaredMarkdownHeader() { return "| key | default | range | unit | what |\n|---|---|---|---|---|\n"; }

/// One Markdown row per declaration: key, default, range, unit, what.
template <class Params>
std::string declaredMarkdownRows(const std::vector<ParamDecl<Params>>& decls, const Params& defaults = Params{}) {
  std::string out;
  for (const ParamDecl<Params>& d : decls) {
    std::string def, range;
    std::visit(
        [&](auto member) {
          using T = std::remove_cv_t<std::remove_reference_t<decltype(declared_detail::memberOf(defaults, member))>>;
          if (!member) return;
          if constexpr (declared_detail::kIsNumber<T>) {
            if constexpr (std::is_same_v<T, float>)
              def = declaredNumberText(declared_detail::memberOf(defaults, member));
            else
              def = declaredNumberText(static_cast<double>(declared_detail::memberOf(defaults, member)));
            range = (d.open_lo ? "(" : "[") + declaredNumberText(d.lo) + ", " + declaredNumberText(d.hi) + "]";
          } else if constexpr (std::is_same_v<T, bool>) {
            def = declared_detail::memberOf(defaults, member) ? "true" : "false";
            range = "true / false";
          } else if constexpr (std::is_same_v<T, std::string>) {
            def = declared_detail::memberOf(defaults, member);
            range = d.choices ? declared_detail::joined(*d.choices, " / ") : "";
          } else {
            def = "[" + declaredNumberText((declared_detail::memberOf(defaults, member))[0]) + ", " + declaredNumberText((declared_detail::memberOf(defaults, member))[1]) +
                  ", " + declaredNumberText((declared_detail::memberOf(defaults, member))[2]) + "]";
            range = "3 x [" + declaredNumberText(d.lo) + ", " + declaredNumberText(d.hi) + "]";
          }
        },
        d.member);
    out += std::string("| `") + d.key + "` | " + def + " | " + range + " | " + d.unit + " | " + d.description + " |\n";
  }
  return out;
}

/// The Markdown table of every declaration (header and rows).
template <class Params>
std::string declaredMarkdownTable(const std::vector<ParamDecl<Params>>& decls, const Params& defaults = Params{}) {
  return declaredMarkdownHeader() + declaredMarkdownRows(decls, defaults);
}

}  // namespace cp
