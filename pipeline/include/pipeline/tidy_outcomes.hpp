#pragma once
// The end of a tidy run: every object's path and final place and why an
// untried one was not delivered, the run's time, the robot's path and mass
// and the interaction effort (tidy_outputs.hpp), and the closing log line
// naming what was not delivered.
#include "pipeline/tidy_session.hpp"
#include "pipeline/tidy_world.hpp"

namespace cp::pipeline {

/// Fills in what `world` says at the end of a run that began at `t0` s.
void closeTidyResult(TidyResult& r, const TidyWorld& world, double t0, double robot_mass_kg);

/// The run's one closing line: delivered of total, time, robot path, effort
/// and the names of those not delivered.
void logTidyResult(const TidyResult& r);

}  // namespace cp::pipeline
