#include "eval/object_figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/angles.hpp"
#include "plots/binned_rate_chart.hpp"
#include "plots/heat_map.hpp"

namespace cp::eval {

namespace {

/// The bin of `v` among `edges` (clamped to the first and last bin).
std::size_t binOf(const std::vector<double>& edges, double v) {
  const std::size_t bins = edges.size() - 1;
  std::size_t b = 0;
  while (b + 1 < bins && v >= edges[b + 1]) ++b;
  return b;
}

std::string edgeText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> binLabels(const std::vector<double>& edges) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) out.push_back(edgeText(edges[i]) + "-" + edgeText(edges[i + 1]));
  return out;
}

/// A file name's part from a controller's name (letters, digits, '_', '-').
std::string stemPart(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return out;
}

}  // namespace

ObjectTally::ObjectTally(const std::vector<sim::ObjectSpec>& objects, ObjectBins bins) : bins_(std::move(bins)) {
  for (const sim::ObjectSpec& o : objects) {
    Properties p;
    // An axis: 0 and 180 degrees are the same direction.
    double yaw = std::fmod(o.friction.easy_axis_yaw, kPi);
    if (yaw < 0.0) yaw += kPi;
    p.axis_angle_deg = yaw * 180.0 / kPi;
    p.axis_ratio = o.friction.easy_axis_ratio;
    p.mass = o.mass;
    p.floor_friction = o.friction.coefficient;
    p.com_offset = o.bounding_radius > 0.0 ? (o.com_offset - o.bounding_centre).norm() / o.bounding_radius : 0.0;
    objects_[o.name] = p;
  }
}

void ObjectTally::add(const TrialResult& r) {
  if (!objects_.count(r.spec.object)) return;
  if (std::find(controllers_.begin(), controllers_.end(), r.spec.controller) == controllers_.end())
    controllers_.push_back(r.spec.controller);
  Counts& c = counts_[{r.spec.controller, r.spec.object}];
  ++c.trials;
  c.success += r.success() ? 1 : 0;
}

ObjectTally::Counts ObjectTally::counts(const std::string& controller, const std::string& object) const {
  const auto it = counts_.find({controller, object});
  return it == counts_.end() ? Counts{} : it->second;
}

std::vector<std::string> ObjectTally::writeFigures(const std::filesystem::path& out) const {
  std::vector<std::string> written;
  // The objects some trial pushed.
  std::set<std::string> swept;
  for (const auto& [key, c] : counts_)
    if (c.trials > 0) swept.insert(key.second);

  bool any_anisotropic = false;
  for (const auto& name : swept) any_anisotropic = any_anisotropic || objects_.at(name).axis_ratio < 1.0;
  if (any_anisotropic) {
    const std::size_t nx = bins_.axis_angle_deg.size() - 1, ny = bins_.axis_ratio.size() - 1;
    for (const std::string& controller : controllers_) {
      plots::HeatMap map;
      map.title = controller + ": success over the rolling axis (anisotropic objects)";
      map.x_label = "rolling axis angle in the object frame [deg]";
      map.y_label = "friction ratio along / across the axis";
      map.x_edges = bins_.axis_angle_deg;
      map.y_edges = bins_.axis_ratio;
      map.trials.assign(nx * ny, 0);
      map.successes.assign(nx * ny, 0);
      for (const auto& name : swept) {
        const Properties& p = objects_.at(name);
        if (!(p.axis_ratio < 1.0)) continue;
        const Counts c = counts(controller, name);
        const std::size_t i = binOf(bins_.axis_ratio, p.axis_ratio) * nx + binOf(bins_.axis_angle_deg, p.axis_angle_deg);
        map.trials[i] += c.trials;
        map.successes[i] += c.success;
      }
      const std::string stem = "anisotropy_" + stemPart(controller);
      plots::writeHeatMap(out / stem, map);
      written.push_back(stem);
    }
  }

  struct Property {
    const char* stem;
    const char* title;
    const char* x_label;
    const std::vector<double>* edges;
    double Properties::*value;
  };
  const Property properties[] = {
      {"success_vs_mass", "success rate against the object's mass", "mass [kg]", &bins_.mass_kg, &Properties::mass},
      {"success_vs_floor_friction", "success rate against the floor friction", "floor friction coefficient",
       &bins_.floor_friction, &Properties::floor_friction},
      {"success_vs_com_offset", "success rate against the centre of mass's offset",
       "centre of mass off the bounding centre [share of the radius]", &bins_.com_offset, &Properties::com_offset},
  };
  for (const Property& prop : properties) {
    const std::size_t bins = prop.edges->size() - 1;
    std::set<std::size_t> used;
    for (const auto& name : swept) used.insert(binOf(*prop.edges, objects_.at(name).*prop.value));
    if (used.size() < 2) continue;
    plots::BinnedRates chart;
    chart.title = prop.title;
    chart.x_label = prop.x_label;
    chart.bin_labels = binLabels(*prop.edges);
    chart.series = controllers_;
    for (const std::string& controller : controllers_) {
      std::vector<int> trials(bins, 0), successes(bins, 0);
      for (const auto& name : swept) {
        const std::size_t b = binOf(*prop.edges, objects_.at(name).*prop.value);
        const Counts c = counts(controller, name);
        trials[b] += c.trials;
        successes[b] += c.success;
      }
      chart.trials.push_back(trials);
      chart.successes.push_back(successes);
    }
    plots::writeBinnedRateChart(out / prop.stem, chart);
    written.push_back(prop.stem);
  }
  return written;
}

}  // namespace cp::eval
