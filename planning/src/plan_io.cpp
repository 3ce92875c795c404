#include "planning/plan_io.hpp"

#include <fstream>
#include <iomanip>

#include "core/errors.hpp"

namespace cp::planning {

namespace {
std::ofstream openForWriting(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw InputError("cannot write " + file.string());
  out << std::setprecision(6) << std::fixed;
  return out;
}
}  // namespace

void writePathCsv(const std::filesystem::path& file, const PlanResult& plan) {
  std::ofstream out = openForWriting(file);
  out << "x,y,clearance\n";
  for (std::size_t i = 0; i < plan.path.size(); ++i)
    out << plan.path[i].x() << ',' << plan.path[i].y() << ',' << (i < plan.clearance.size() ? plan.clearance[i] : 0.0)
        << '\n';
}

void writeCorridorJson(const std::filesystem::path& file, const cp::Corridor& corridor, const PlanResult& plan) {
  std::ofstream out = openForWriting(file);
  out << "{\n  \"width\": " << corridor.width() << ",\n  \"widths\": [";
  for (std::size_t i = 0; i < corridor.widths().size(); ++i) out << (i ? ", " : "") << corridor.widths()[i];
  out << "],\n  \"zeta\": " << corridor.zeta() << ",\n  \"length_m\": " << corridor.path().length()
      << ",\n  \"robot_radius\": " << corridor.robotRadius() << ",\n  \"object_radius\": " << corridor.objectRadius()
      << ",\n  \"algorithm\": \"" << plan.algorithm << "\",\n  \"planning_time_s\": " << plan.planning_time_s
      << "\n}\n";
}

}  // namespace cp::planning
