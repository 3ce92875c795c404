// `corridor_push tags`: printable tags of a scene (or --ids): one PNG per
// tag with its DPI stored, and A4 PDFs at true scale (docs/cli.md). Logic
// lives in calib/tag_sheet and calib/tag_pdf.
#include <spdlog/spdlog.h>

#include <filesystem>

#include "calib/tag_pdf.hpp"
#include "calib/tag_sheet.hpp"
#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/logging.hpp"
#include "perception/tag_family.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/scene.hpp"

namespace {

struct TagsOptions {
  cp::app::CommonOptions common;
  std::vector<int> ids;
  double size = 0.0;
  int dpi = 300;
  std::string family;
};

/// The scene the sizes come from: --config, else the embedded scene.
std::filesystem::path sceneFile(const TagsOptions& o) {
  if (!o.common.config.empty()) return o.common.config;
  const auto embedded = cp::app::defaultScenePath();
  return std::filesystem::exists(embedded) ? embedded : std::filesystem::path();
}

int runTags(const TagsOptions& o) {
  cp::setupLogging(o.common.log_level);
  std::string family = o.family;
  std::vector<cp::calib::TagPrint> tags;
  const std::filesystem::path scene = sceneFile(o);
  if (!scene.empty()) {
    // The one validating load (a misspelt key anywhere is refused as by
    // `sim`), then the tags, which this command cannot do without.
    (void)cp::pipeline::loadScene(scene, cp::pipeline::SceneUse::Tool);
    const auto layout = cp::perception::loadTagLayout(cp::YamlReader::fromFile(scene).child("tags"));
    if (family.empty()) family = layout.family;
    tags = cp::calib::tagsOfLayout(layout);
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
        throw cp::InputError("--ids: tag " + std::to_string(id) + " is not in the scene " +
                             (scene.empty() ? std::string("(none given)") : scene.string()) +
                             ", so it has no size: pass --size METRES");
      picked.push_back(t);
    }
    tags = picked;
  } else if (o.size > 0.0) {
    for (auto& t : tags) t.size_m = o.size;
  }
  if (tags.empty()) throw cp::InputError("tags: nothing to print: pass --config scene.yaml or --ids 0,1,10 --size 0.16");
  if (!scene.empty()) spdlog::info("tags: sizes from {}{}", scene.string(), o.size > 0.0 ? " (--size overrides)" : "");
  cp::calib::TagSheetParams params;
  params.dpi = o.dpi;
  const cp::perception::TagFamilyHandle handle(family);
  // Rendered before the folder is made: a bad id or size leaves nothing behind.
  for (const auto& t : tags) (void)cp::calib::renderTagSheet(handle, t, params);
  const auto out = cp::app::prepareOutput(o.common, "tags");
  for (const auto& f : cp::calib::writeTagSheets(handle, tags, params, out)) spdlog::info("wrote {}", f.string());
  const auto pdf = out / (family + "_tags_A4.pdf");
  const auto sheet = cp::calib::writeTagPdf(handle, tags, cp::calib::TagPdfParams{}, pdf);
  for (const auto& w : sheet.warnings) spdlog::warn("{}", w);
  spdlog::info("wrote {} ({} A4 page{}, each with a 10 cm check bar)", pdf.string(), sheet.pages,
               sheet.pages == 1 ? "" : "s");
  spdlog::info("print the PDF at actual size (100 %), or a PNG at its {} DPI with no scaling; check the bar and "
               "measure each black edge before use", o.dpi);
  return cp::kExitOk;
}

cp::app::Registration reg{"tags", [](CLI::App& parent) -> cp::app::Runner {
  auto opts = std::make_shared<TagsOptions>();
  auto* cmd = parent.add_subcommand(
      "tags", "printable tags of a scene: a PNG per tag (its DPI stored) and A4 PDFs at true scale");
  cp::app::addCommonOptions(*cmd, opts->common, cp::app::kConfigOption | cp::app::kOutOption);
  cmd->add_option("--ids", opts->ids, "tag ids to print, e.g. 0,1 (default: every tag of the scene)")->delimiter(',');
  cmd->add_option("--size", opts->size,
                  "black border edge, metres (default: each tag's size in the scene: --config, else the embedded "
                  "data/scene.yaml)");
  cmd->add_option("--dpi", opts->dpi, "printer resolution");
  cmd->add_option("--family", opts->family, "tag family (default: the scene's, else tag36h11)");
  return [opts]() { return runTags(*opts); };
}};

}  // namespace
