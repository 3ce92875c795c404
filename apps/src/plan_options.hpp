#pragma once
// The options of `corridor_push plan` and their bounds. The numeric options
// override the scene, so their variables hold "not given" sentinels: a given
// value is checked, never silently ignored (`--object-radius nan` is an error).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "common_options.hpp"

namespace cp::app {

struct PlanOptions {
  CommonOptions common;
  std::string map;
  std::vector<double> start, goal;
  double object_radius = 0.0;
  double robot_radius = 0.0;
  std::string algorithm;
  double time_limit = 0.0;
  long long seed = -1;
  std::string width_mode;
  double max_width = -1.0;
  /// Set after parsing: which numeric options were given (a given value is
  /// checked, never silently ignored: `--object-radius nan` is an error).
  const CLI::Option* object_radius_opt = nullptr;
  const CLI::Option* robot_radius_opt = nullptr;
  const CLI::Option* time_limit_opt = nullptr;
  const CLI::Option* max_width_opt = nullptr;
  const CLI::Option* seed_opt = nullptr;
};

/// True when the option was given on the command line.
inline bool given(const CLI::Option* opt) { return opt != nullptr && opt->count() > 0; }

/// Bounds on the command line's numbers (InputError naming the option).
void checkPlanOptions(const PlanOptions& o);

}  // namespace cp::app
