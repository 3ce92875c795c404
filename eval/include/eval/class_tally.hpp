#pragma once
// Success and delivery per object class (sim/object_class.hpp: circle, box,
// polygon, union by footprint, anisotropic across them, rail among those), per
// (controller, path, width): summary.md's tables per class. Like EvalTally
// its size depends on the cells and the classes, never on the trials.
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "eval/trial_runner.hpp"
#include "sim/object_set.hpp"

namespace cp::eval {

/// The classes eval reports, in the order of summary.md.
const std::vector<std::string>& objectClassNames();  // circle, box, polygon, union, anisotropic, rail

/// The classes of one object: its shape class, plus "anisotropic" when its
/// easy_axis_ratio < 1 and "rail" when it is <= sim::kRailMaxEasyAxisRatio.
std::vector<std::string> objectClassesOf(const sim::ObjectSpec& object);

class ClassTally {
 public:
  /// The classes of every object a trial may name.
  explicit ClassTally(const std::vector<sim::ObjectSpec>& objects);
  /// Counts the trial in each class of its object (an unknown name counts in none).
  void add(const TrialResult& r);

  struct Counts {
    std::uint64_t trials = 0;
    std::uint64_t success = 0;
    std::uint64_t delivered = 0;
  };
  /// The counts of (class, controller, path, width); zeros when none.
  Counts counts(const std::string& cls, const std::string& controller, const std::string& path, double width) const;
  /// Objects of the set in the class.
  int objectsIn(const std::string& cls) const;

  /// "## Per object class": one table per class with objects (rows:
  /// controller and path, columns: widths, cells "success % / delivered %
  /// (trials)"), a line for the classes without any.
  std::string markdown() const;

 private:
  std::map<std::string, std::vector<std::string>> classes_;  // object name -> classes
  std::map<std::string, int> objects_in_;
  std::map<std::tuple<std::string, std::string, std::string, double>, Counts> counts_;
  std::vector<std::string> controllers_, paths_;  // in the order the trials first named them
  std::vector<double> widths_;
};

}  // namespace cp::eval
