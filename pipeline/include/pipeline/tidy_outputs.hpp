#pragma once
// What a tidy run writes (docs/formats.md): summary.json (the room's
// totals and every object's outcome) and tidy.csv (one row per object).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "pipeline/tidy_session.hpp"

namespace cp::pipeline {

/// m0 l0 / (m0 l0 + sum_i m_i l_i); 1 when nothing moved at all.
double interactionEffort(double robot_mass, double robot_path, const std::vector<ObjectOutcome>& objects);

nlohmann::json tidySummaryJson(const TidyResult& r);

/// summary.json and tidy.csv in `dir`, each written atomically; a failure
/// is a RuntimeFault naming the file.
void writeTidyOutputs(const TidyResult& r, const std::filesystem::path& dir);

}  // namespace cp::pipeline
