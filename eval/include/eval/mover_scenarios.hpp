#pragma once
// `eval --movers`: people added to each trial's world, their routes drawn
// (seeded by the trial) relative to the trial's protocol path and corridor:
//  - crossing: walks across the corridor ahead of the object's start, from
//    well outside one edge to well outside the other;
//  - oncoming: walks from near the goal along the corridor towards the
//    robot, then steps out of it sideways;
//  - standing: walks into the corridor ahead, stands in it for a while,
//    walks out the other side;
//  - beside: stands just outside the corridor for the whole trial;
//  - mixed: one of the four, drawn per trial.
#include <cstdint>
#include <string>
#include <vector>

#include "core/path.hpp"
#include "sim/mover.hpp"

namespace cp::eval {

/// The kinds --movers accepts, in the order of docs/cli.md.
const std::vector<std::string>& moverScenarioNames();

/// Throws cp::InputError naming --movers and the value unless `kind` is one
/// of moverScenarioNames().
void validateMoverScenario(const std::string& kind);

struct MoverScenario {
  std::string kind;                  ///< what was drawn (mixed: the one chosen)
  std::vector<sim::MoverSpec> movers;
};

/// The movers of one trial along `path` (corridor `width`); deterministic
/// for a seed. Every route starts at least 1 m ahead of the path's start
/// along it, away from where the robot and the object stand.
MoverScenario drawMoverScenario(const std::string& kind, const Path& path, double width, std::uint64_t seed);

}  // namespace cp::eval
