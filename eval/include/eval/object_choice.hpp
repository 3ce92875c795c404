#pragma once
// Which objects a sweep pushes: an object file (the protocol's, or
// --objects-file) and the names picked from it, or a set drawn at random
// (--objects random:N --object-seed S, sim/random_objects.hpp) that is
// written to the output folder as objects.yaml, so any of its trials can be
// run again alone with --objects-file.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/object_set.hpp"
#include "sim/world.hpp"

namespace cp::eval {

/// eval's object options.
struct ObjectChoice {
  std::string objects = "all";               ///< --objects: all | name,name,... | random:N
  std::filesystem::path objects_file;        ///< --objects-file; empty: `default_file`
  std::optional<std::uint64_t> object_seed;  ///< --object-seed (random:N only; default 1)
};

struct SweepObjects {
  std::vector<sim::ObjectSpec> set;  ///< every object a trial may take
  std::vector<std::string> swept;    ///< the names swept; empty: every object of `set`
  bool drawn = false;                ///< random:N
  int count = 0;                     ///< random:N's N
  std::uint64_t seed = 0;            ///< the object seed of a drawn set
  int immovable_redrawn = 0;         ///< draws the feasibility rule refused (sim/README.md)
};

/// The objects of a sweep. A drawn set uses `world` for its feasibility rule
/// (the robot's drive force, the floor's friction scale). InputError (exit 2)
/// naming the option: random:N with --objects-file, --object-seed without
/// random:N, a bad N, an unknown name, and the loader's errors for the file.
SweepObjects chooseSweepObjects(const ObjectChoice& choice, const std::filesystem::path& default_file,
                                const sim::WorldParams& world);

/// The drawn set as `dir`/objects.yaml, its header naming how it was drawn
/// and how to run it again; nothing for a set read from a file.
void writeDrawnObjects(const SweepObjects& objects, const std::filesystem::path& dir);

}  // namespace cp::eval
