// `corridor_push tags`: printable PNGs of the tags a scene uses (or --ids),
// at a given size and DPI (docs/cli.md). Logic lives in calib/tag_sheet.
#include <spdlog/spdlog.h>

#include <map>

#include "calib/tag_sheet.hpp"
#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "perception/tag_family.hpp"
#include "perception/tag_layout.hpp"

namespace {

struct TagsOptions {
  cp::app::CommonOptions common;
  std::vector<int> ids;
  double size = 0.0;
  int dpi = 300;
  std::string family;
};

int runTags(const TagsOptions& o) {
  const auto out = cp::app::prepareOutput(o.common, "tags");
  std::string family = o.family;
  std::vector<cp::calib::TagPrint> tags;
  std::map<int, double> scene_size;
  if (!o.common.config.empty()) {
    const auto scene = cp::YamlReader::fromFile(o.common.config);
    const auto layout = cp::perception::loadTagLayout(scene.child("tags"));
    if (family.empty()) family = layout.family;
    tags = cp::calib::tagsOfLayout(layout);
    for (const auto& t : tags) scene_size[t.id] = t.size_m;
  }
  if (family.empty()) family = "tag36h11";
  if (!o.ids.empty()) {
    // --ids picks from the scene (keeping its sizes) or prints ids it lacks at --size.
    std::vector<cp::calib::TagPrint> picked;
    for (int id : o.ids) {
      cp::calib::TagPrint t{id, o.size, ""};
      for (const auto& s : tags)
        if (s.id == id) t = s;
      if (o.size > 0.0) t.size_m = o.size;
      if (!(t.size_m > 0.0))
        throw cp::InputError("--ids: tag " + std::to_string(id) + " has no size (not in the scene): pass --size METRES");
      picked.push_back(t);
    }
    tags = picked;
  } else if (o.size > 0.0) {
    for (auto& t : tags) t.size_m = o.size;
  }
  if (tags.empty()) throw cp::InputError("tags: nothing to print: pass --config scene.yaml or --ids 0,1,10 --size 0.16");
  cp::calib::TagSheetParams params;
  params.dpi = o.dpi;
  const cp::perception::TagFamilyHandle handle(family);
  for (const auto& f : cp::calib::writeTagSheets(handle, tags, params, out)) spdlog::info("wrote {}", f.string());
  spdlog::info("print at {} DPI with no scaling; measure the black edge before use", o.dpi);
  return cp::kExitOk;
}

cp::app::Registration reg{"tags", [](CLI::App& parent) -> cp::app::Runner {
  auto opts = std::make_shared<TagsOptions>();
  auto* cmd = parent.add_subcommand("tags", "write printable tag PNGs (a given size and DPI) for the ids a scene uses");
  cp::app::addCommonOptions(*cmd, opts->common);
  cmd->add_option("--ids", opts->ids, "tag ids to print (default: every tag of the scene)")->delimiter(',');
  cmd->add_option("--size", opts->size, "black border edge, metres (default: each tag's size in the scene)");
  cmd->add_option("--dpi", opts->dpi, "printer resolution");
  cmd->add_option("--family", opts->family, "tag family (default: the scene's, else tag36h11)");
  return [opts]() { return runTags(*opts); };
}};

}  // namespace
