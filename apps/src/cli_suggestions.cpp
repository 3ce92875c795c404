#include "cli_suggestions.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace cp::app {

std::size_t editDistance(const std::string& a, const std::string& b) {
  // Damerau-Levenshtein (optimal string alignment), rows of the DP table.
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string nearestName(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_d = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) best = c, best_d = d;
  }
  return best;
}

namespace {

std::string commandPath(const CLI::App* app) {
  std::string path;
  for (const CLI::App* a = app; a && a->get_parent(); a = a->get_parent())
    path = a->get_name() + (path.empty() ? "" : " " + path);
  return path;
}

/// "corridor_push: " or "corridor_push calibrate floor: ".
std::string prefix(const CLI::App* app) {
  const std::string path = commandPath(app);
  return "corridor_push" + (path.empty() ? std::string() : " " + path) + ": ";
}

std::vector<std::string> subcommandNames(CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app->get_subcommands({})) names.push_back(s->get_name());
  return names;
}

std::string joined(const std::vector<std::string>& v) {
  return std::accumulate(v.begin(), v.end(), std::string(),
                         [](const std::string& a, const std::string& b) { return a.empty() ? b : a + ", " + b; });
}

/// The option `name` ("--config", "-h") of `app`, or null.
const CLI::Option* findOption(CLI::App* app, const std::string& name) {
  for (const CLI::Option* o : app->get_options())
    if (o->check_name(name)) return o;
  return nullptr;
}

bool hasPositionals(CLI::App* app) {
  for (const CLI::Option* o : app->get_options())
    if (!o->nonpositional()) return true;
  return false;
}

std::vector<std::string> longNames(CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app->get_options())
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
  return names;
}

}  // namespace

std::string explainRefusal(CLI::App& app, const std::vector<std::string>& args) {
  CLI::App* current = &app;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& t = args[i];
    if (t == "--") break;
    if (t.size() > 1 && t[0] == '-' && !(t.size() > 1 && (std::isdigit(static_cast<unsigned char>(t[1])) || t[1] == '.'))) {
      const std::string name = t.substr(0, t.find('='));
      const CLI::Option* o = findOption(current, name);
      if (!o) {
        const std::string where = commandPath(current);
        const std::string near = name.rfind("--", 0) == 0 ? nearestName(name, longNames(current)) : "";
        return prefix(current) + "unknown option " + name +
               (near.empty() ? " (corridor_push " + where + (where.empty() ? "" : " ") + "--help lists them)"
                             : ": did you mean " + near + "?");
      }
      // Skip the option's values (a value glued with '=' is none apart).
      if (t.find('=') == std::string::npos) {
        const int values = o->get_items_expected_max();
        for (int k = 0; k < values && i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0; ++k) ++i;
      }
      continue;
    }
    // A word: a subcommand of `current`, a positional argument, or a typo.
    if (CLI::App* sub = [&]() -> CLI::App* {
          for (CLI::App* s : current->get_subcommands({}))
            if (s->check_name(t)) return s;
          return nullptr;
        }()) {
      current = sub;
      continue;
    }
    if (!current->get_subcommands({}).empty() && !hasPositionals(current)) {
      const std::string where = commandPath(current);
      const std::string near = nearestName(t, subcommandNames(current));
      return prefix(current) + (where.empty() ? "unknown command '" : "unknown subcommand '") + t + "'" +
             (near.empty() ? ": one of " + joined(subcommandNames(current)) : ": did you mean " + near + "?");
    }
  }
  if (current->get_require_subcommand_min() > 0 && !current->get_subcommands({}).empty()) {
    const std::string where = commandPath(current);
    return prefix(current) + (where.empty() ? "a command is required: " : "a subcommand is required: ") +
           joined(subcommandNames(current)) + " (corridor_push " + where + (where.empty() ? "" : " ") + "--help)";
  }
  return "";
}

}  // namespace cp::app
