#pragma once
// Better messages for command lines CLI11 refuses: a mistyped subcommand or
// option is named with the nearest known one ("sim: unknown option --confg:
// did you mean --config?", "unknown command 'simm': did you mean sim?"), a
// missing command lists the commands. Only used after CLI11 refused the
// line; its own message stands when nothing here applies.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace cp::app {

/// Edit distance (insertions, deletions, substitutions, adjacent swaps).
std::size_t editDistance(const std::string& a, const std::string& b);

/// The candidate nearest to `word` when it is close enough to be a typo
/// (distance <= max(2, a third of its length)), else "".
std::string nearestName(const std::string& word, const std::vector<std::string>& candidates);

/// The message ("corridor_push sim: unknown option --confg: did you mean
/// --config?") for `args` (argv without the program name) that `app`
/// refused, or "" when no mistyped name is found.
std::string explainRefusal(CLI::App& app, const std::vector<std::string>& args);

}  // namespace cp::app
