#include "eval/object_choice.hpp"

#include <sstream>

#include "core/errors.hpp"
#include "sim/object_set_writer.hpp"
#include "sim/random_objects.hpp"

namespace cp::eval {

namespace {

// The names of a comma-separated list, each without surrounding blanks; empty entries dropped.
std::vector<std::string> splitNames(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) {
    const std::size_t b = item.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    out.push_back(item.substr(b, item.find_last_not_of(" \t") + 1 - b));
  }
  return out;
}

}  // namespace

SweepObjects chooseSweepObjects(const ObjectChoice& choice, const std::filesystem::path& default_file,
                                const sim::WorldParams& world) {
  SweepObjects out;
  if (const std::optional<int> n = sim::parseRandomObjectCount(choice.objects, "--objects")) {
    if (!choice.objects_file.empty())
      throw InputError("--objects-file: not with --objects " + choice.objects +
                       " (a drawn set is written to the output folder as objects.yaml; give that file "
                       "with --objects all or names instead)");
    const sim::RandomObjectDraw draw = sim::drawRandomObjects(*n, choice.object_seed.value_or(1), world);
    out.set = draw.objects;
    out.drawn = true;
    out.count = *n;
    out.seed = choice.object_seed.value_or(1);
    out.immovable_redrawn = draw.immovable_redrawn;
    return out;
  }
  if (choice.object_seed)
    throw InputError("--object-seed: only with --objects random:N (got --objects " + choice.objects + ")");
  out.set = sim::loadObjectSet(choice.objects_file.empty() ? default_file : choice.objects_file);
  if (choice.objects != "all") {
    out.swept = splitNames(choice.objects);
    if (out.swept.empty()) throw InputError("--objects: must be all, random:N or name,name,... (got '" +
                                            choice.objects + "')");
    for (const std::string& name : out.swept) sim::findObject(out.set, name);
  }
  return out;
}

void writeDrawnObjects(const SweepObjects& objects, const std::filesystem::path& dir) {
  if (!objects.drawn) return;
  std::ostringstream header;
  header << "Drawn by eval --objects random:" << objects.count << " --object-seed " << objects.seed
         << " (sim/README.md, \"Random objects\";\n"
         << objects.immovable_redrawn << " draws the robot could not slide were drawn again).\n"
         << "Run any trial again alone: eval --objects-file objects.yaml --objects NAME (the same other options).";
  sim::writeObjectSet(objects.set, dir / "objects.yaml", header.str());
}

}  // namespace cp::eval
