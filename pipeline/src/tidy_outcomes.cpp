#include "pipeline/tidy_outcomes.hpp"

#include <spdlog/spdlog.h>

#include "core/errors.hpp"
#include "pipeline/tidy_outputs.hpp"

namespace cp::pipeline {

void closeTidyResult(TidyResult& r, const TidyWorld& world, double t0, double robot_mass_kg) {
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    ObjectOutcome& o = r.objects[i];
    o.path_m = world.objectPath(static_cast<int>(i));
    o.final_position = world.objectCentre(static_cast<int>(i));
    if (!o.delivered && o.reason.empty()) o.reason = r.runtime_fault ? "run ended by a fault" : "not tried";
  }
  r.time_s = world.time() - t0;
  r.robot_path_m = world.robotPath();
  r.robot_mass_kg = robot_mass_kg;
  r.effort = interactionEffort(r.robot_mass_kg, r.robot_path_m, r.objects);
}

void logTidyResult(const TidyResult& r) {
  std::string missing;
  for (const ObjectOutcome& o : r.objects)
    if (!o.delivered) missing += (missing.empty() ? "" : ", ") + o.name;
  spdlog::info("tidy: {} of {} delivered in {:.1f} s, robot path {:.1f} m, effort {:.3f}{}{}", r.delivered,
               r.objects.size(), r.time_s, r.robot_path_m, r.effort, missing.empty() ? "" : "; not delivered: ",
               missing);
}

int exitCodeOf(const TidyResult& r) {
  if (r.runtime_fault) return kExitRuntimeFault;
  return r.delivered == static_cast<int>(r.objects.size()) ? kExitOk : kExitTaskFailed;
}

}  // namespace cp::pipeline
