#include "eval/class_tally.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>

#include "sim/object_class.hpp"

namespace cp::eval {

namespace {

std::string percent(std::uint64_t num, std::uint64_t den) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * static_cast<double>(num) / static_cast<double>(den));
  return buf;
}

void remember(std::vector<std::string>& order, const std::string& v) {
  if (std::find(order.begin(), order.end(), v) == order.end()) order.push_back(v);
}

}  // namespace

const std::vector<std::string>& objectClassNames() {
  static const std::vector<std::string> names{"circle", "box", "polygon", "union", "anisotropic", "rail"};
  return names;
}

std::vector<std::string> objectClassesOf(const sim::ObjectSpec& object) {
  std::vector<std::string> c{sim::shapeClassName(sim::shapeClassOf(object))};
  if (sim::isAnisotropic(object)) c.push_back("anisotropic");
  if (sim::isRail(object)) c.push_back("rail");
  return c;
}

ClassTally::ClassTally(const std::vector<sim::ObjectSpec>& objects) {
  for (const sim::ObjectSpec& o : objects) {
    classes_[o.name] = objectClassesOf(o);
    for (const std::string& c : classes_[o.name]) ++objects_in_[c];
  }
}

void ClassTally::add(const TrialResult& r) {
  const auto it = classes_.find(r.spec.object);
  if (it == classes_.end()) return;
  remember(controllers_, r.spec.controller);
  remember(paths_, r.spec.path);
  if (std::find(widths_.begin(), widths_.end(), r.spec.width) == widths_.end()) widths_.push_back(r.spec.width);
  for (const std::string& c : it->second) {
    Counts& n = counts_[{c, r.spec.controller, r.spec.path, r.spec.width}];
    ++n.trials;
    n.success += r.success() ? 1 : 0;
    n.delivered += r.delivered ? 1 : 0;
  }
}

ClassTally::Counts ClassTally::counts(const std::string& cls, const std::string& controller, const std::string& path,
                                      double width) const {
  const auto it = counts_.find({cls, controller, path, width});
  return it == counts_.end() ? Counts{} : it->second;
}

int ClassTally::objectsIn(const std::string& cls) const {
  const auto it = objects_in_.find(cls);
  return it == objects_in_.end() ? 0 : it->second;
}

std::string ClassTally::markdown() const {
  std::vector<double> widths = widths_;
  std::sort(widths.begin(), widths.end(), std::greater<>());  // wide to narrow, as the other tables
  std::ostringstream md;
  md << "## Per object class\n\n"
        "Shape classes by footprint (one circle; one rectangle; one other convex polygon; two or more parts), "
        "anisotropic = easy_axis_ratio < 1, across them, and rail = easy_axis_ratio <= 0.3 among those (objects that "
        "roll along their axis like a caster cart). Each cell: success / delivered (trials).\n\n";
  std::vector<std::string> empty;
  for (const std::string& cls : objectClassNames()) {
    const int n = objectsIn(cls);
    if (n == 0) {
      empty.push_back(cls);
      continue;
    }
    md << "### " << cls << " (" << n << (n == 1 ? " object" : " objects") << ")\n\n| controller | path |";
    for (double w : widths) md << " w = " << w << " m |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < widths.size(); ++i) md << "---|";
    md << "\n";
    for (const std::string& ctrl : controllers_)
      for (const std::string& path : paths_) {
        md << "| " << ctrl << " | " << path << " |";
        for (double w : widths) {
          const Counts c = counts(cls, ctrl, path, w);
          if (c.trials == 0)
            md << " - |";
          else
            md << " " << percent(c.success, c.trials) << " / " << percent(c.delivered, c.trials) << " (" << c.trials
               << ") |";
        }
        md << "\n";
      }
    md << "\n";
  }
  if (!empty.empty()) {
    md << "No objects of the set in:";
    for (const std::string& c : empty) md << " " << c;
    md << ".\n\n";
  }
  return md.str();
}

}  // namespace cp::eval
