#pragma once
// Success against the properties of the objects (a drawn set varies them
// all, sim/README.md "Random objects"): per (controller, object) counts,
// kept while the trials stream past (the size depends on the objects and
// controllers, never on the trials), and the figures drawn from them:
//  - anisotropy_<controller>: a heat map over the rolling axis's angle
//    (easy_axis_yaw in the object's frame, degrees) x its friction ratio
//    (easy_axis_ratio), the anisotropic objects only;
//  - success_vs_mass, success_vs_floor_friction, success_vs_com_offset: the
//    rate per bin of mass (kg), floor friction coefficient and centre-of-mass
//    offset (|com_offset - bounding centre| / bounding radius), a bar per
//    controller, the trials per bin written above.
// Each is written only when the sweep has the data: the heat maps when some
// swept object is anisotropic, a property's chart when the swept objects
// fall into at least two of its bins.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "eval/trial_runner.hpp"
#include "sim/object_set.hpp"

namespace cp::eval {

/// The bin edges of the figures (values outside go to the first or last bin).
struct ObjectBins {
  std::vector<double> axis_angle_deg{0, 30, 60, 90, 120, 150, 180};
  std::vector<double> axis_ratio{0.05, 0.1, 0.2, 0.3, 0.5, 1.0};
  std::vector<double> mass_kg{0.1, 0.3, 1.0, 3.0, 8.0};
  std::vector<double> floor_friction{0.05, 0.25, 0.45, 0.65, 0.9};
  std::vector<double> com_offset{0.0, 0.1, 0.2, 0.3, 0.45, 1.0};
};

class ObjectTally {
 public:
  explicit ObjectTally(const std::vector<sim::ObjectSpec>& objects, ObjectBins bins = {});
  /// Counts the trial for its (controller, object); an unknown object counts nowhere.
  void add(const TrialResult& r);

  struct Counts {
    int trials = 0;
    int success = 0;
  };
  Counts counts(const std::string& controller, const std::string& object) const;

  /// Writes the figures the data allows into `out`; returns their stems
  /// (without .png / .svg) in the order written.
  std::vector<std::string> writeFigures(const std::filesystem::path& out) const;

 private:
  struct Properties {
    double axis_angle_deg = 0.0, axis_ratio = 1.0, mass = 0.0, floor_friction = 0.0, com_offset = 0.0;
  };
  std::map<std::string, Properties> objects_;
  std::map<std::pair<std::string, std::string>, Counts> counts_;  // (controller, object)
  std::vector<std::string> controllers_;                          // in the order the trials first named them
  ObjectBins bins_;
};

}  // namespace cp::eval
