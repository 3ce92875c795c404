#pragma once
// The app's warnings and errors (spdlog, from any module and thread) to the
// web console's log panel: what reached only the terminal before (the
// corridor-width warning, the robot link, odometry and video warnings).
#include <functional>

#include "ui/console_data.hpp"

namespace cp::pipeline {

/// While set, every spdlog message at warn or above also goes to `to`
/// (called on the logging thread); an empty function detaches. One target
/// per process (one console).
void forwardWarnings(std::function<void(const ui::LogLine&)> to);

}  // namespace cp::pipeline
