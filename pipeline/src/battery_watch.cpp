#include "pipeline/battery_watch.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

namespace cp::pipeline {

std::optional<std::string> batteryWarning(const std::optional<robot_io::PowerState>& power) {
  if (!power || !power->battery_low) return std::nullopt;
  char msg[200];
  std::snprintf(msg, sizeof msg,
                "robot battery low (%.1f V): the robot shuts itself down soon; charge it after this push", power->voltage);
  return std::string(msg);
}

void BatteryWatch::onTick(const TickRecord&) {
  if (warned_) return;
  if ((warned_ = batteryWarning(driver_.power()))) spdlog::warn("{}", *warned_);
}

}  // namespace cp::pipeline
