#include "help_formatter.hpp"

#include <algorithm>

namespace cp::app {

namespace {

/// CLI11's type name ("FLOAT:NUMBER in [0.1, 3600]", "TEXT:{ours,paper}",
/// "INT") split at its first ':' into the type and what its check allows.
std::pair<std::string, std::string> typeAndCheck(const CLI::Option* opt) {
  const std::string t = opt->get_type_name();
  const auto colon = t.find(':');
  if (colon == std::string::npos) return {t, ""};
  return {t.substr(0, colon), t.substr(colon + 1)};
}

std::string placeholder(const std::string& type) {
  if (type == "FLOAT" || type == "INT" || type == "UINT") return "NUMBER";
  return "VALUE";
}

/// A default worth showing: not empty, not an empty list or a bare zero
/// that means "not given" (their descriptions say what applies then).
bool shownDefault(const std::string& d) { return !d.empty() && d != "[]" && d != "\"\""; }

}  // namespace

std::string PlainHelpFormatter::make_option_name(const CLI::Option* opt, bool is_positional) const {
  if (is_positional) return opt->get_name(true, false);
  std::string names;
  for (const auto& s : opt->get_snames()) names += (names.empty() ? "-" : ", -") + s;
  for (const auto& l : opt->get_lnames()) names += (names.empty() ? "--" : ", --") + l;
  return names;
}

std::string PlainHelpFormatter::make_option_opts(const CLI::Option* opt) const {
  if (opt->get_expected_max() == 0) return "";  // a flag takes no value
  const std::string word = placeholder(typeAndCheck(opt).first);
  std::string out;
  if (opt->get_expected_max() >= CLI::detail::expected_max_vector_size) {
    out = " " + (word == "NUMBER" ? std::string("NUMBER,...") : std::string("LIST"));
  } else {
    for (int i = 0; i < std::max(1, opt->get_expected_min()); ++i) out += " " + word;
    if (opt->get_expected_min() == 0) out = " [" + word + "]";
  }
  if (opt->get_required()) out += " (required)";
  return out;
}

std::string PlainHelpFormatter::make_option_desc(const CLI::Option* opt) const {
  std::string desc = opt->get_description();
  if (opt->get_expected_max() == 0) return desc;  // a flag: no value, no default
  std::string check = typeAndCheck(opt).second;
  // "NUMBER in [0.1, 3600]" -> "0.1 .. 3600"; "{a,b}" -> "a | b".
  if (check.rfind("NUMBER in [", 0) == 0 && check.back() == ']') {
    check = check.substr(11, check.size() - 12);
    const auto comma = check.find(", ");
    if (comma != std::string::npos) check = check.substr(0, comma) + " .. " + check.substr(comma + 2);
    desc += " (range " + check + ")";
  } else if (check.size() > 2 && check.front() == '{' && check.back() == '}') {
    std::string choices = check.substr(1, check.size() - 2);
    std::string spaced;
    for (char c : choices) spaced += c == ',' ? std::string(" | ") : std::string(1, c);
    if (desc.find(spaced) == std::string::npos) desc += " (" + spaced + ")";
  }
  const std::string d = opt->get_default_str();
  if (shownDefault(d) && desc.find("default") == std::string::npos) desc += " (default " + d + ")";
  return desc;
}

}  // namespace cp::app
