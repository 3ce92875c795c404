#include "pipeline/tidy_outputs.hpp"

#include <cmath>
#include <sstream>

#include "core/atomic_file.hpp"

namespace cp::pipeline {

namespace {

// JSON has no NaN: an undelivered object's time is null.
nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

double interactionEffort(double robot_mass, double robot_path, const std::vector<ObjectOutcome>& objects) {
  const double robot = robot_mass * robot_path;
  double total = robot;
  for (const ObjectOutcome& o : objects) total += o.mass_kg * o.path_m;
  return total > 0.0 ? robot / total : 1.0;
}

nlohmann::json tidySummaryJson(const TidyResult& r) {
  nlohmann::json j;
  j["objects_total"] = r.objects.size();
  j["objects_delivered"] = r.delivered;
  j["all_delivered"] = r.delivered == static_cast<int>(r.objects.size());
  j["time_s"] = r.time_s;
  j["robot_path_m"] = r.robot_path_m;
  j["robot_mass_kg"] = r.robot_mass_kg;
  j["effort"] = r.effort;
  j["corridor_violated"] = r.corridor_violated;
  j["static_violations"] = r.static_violations;
  j["static_violations_circle"] = r.static_violations_circle;
  j["edge_violations"] = r.edge_violations;
  j["backouts"] = r.backouts;
  j["ways_cleared"] = r.ways_cleared;
  j["runtime_fault"] = r.runtime_fault;
  if (r.runtime_fault) j["fault"] = r.fault;
  j["stopped_by_operator"] = r.stopped_by_operator;
  nlohmann::json times = nlohmann::json::array(), objects = nlohmann::json::array();
  for (const ObjectOutcome& o : r.objects) {
    times.push_back(numberOrNull(o.delivered ? o.delivered_at_s : NAN));
    objects.push_back({{"name", o.name},
                       {"tag", o.tag},
                       {"delivered", o.delivered},
                       {"order", o.order},
                       {"delivered_at_s", numberOrNull(o.delivered ? o.delivered_at_s : NAN)},
                       {"attempts", o.attempts},
                       {"push_time_s", o.push_time_s},
                       {"path_m", o.path_m},
                       {"mass_kg", o.mass_kg},
                       {"goal", {o.goal.x(), o.goal.y()}},
                       {"final_position", {o.final_position.x(), o.final_position.y()}},
                       {"corridor_violated", o.corridor_violated},
                       {"static_violations", o.static_violations},
                       {"static_violations_circle", o.static_violations_circle},
                       {"shoved_in", o.shoved_in},
                       {"reason", o.reason}});
  }
  j["delivery_times_s"] = times;
  j["objects"] = objects;
  return j;
}

void writeTidyOutputs(const TidyResult& r, const std::filesystem::path& dir) {
  writeFileAtomically(dir / "summary.json", tidySummaryJson(r).dump(2) + "\n");
  std::ostringstream csv;
  csv.precision(6);
  csv << "name,tag,delivered,order,delivered_at_s,attempts,push_time_s,path_m,mass_kg,goal_x,goal_y,final_x,"
         "final_y,corridor_violated,static_violations,static_violations_circle,shoved_in,reason\n";
  for (const ObjectOutcome& o : r.objects) {
    std::string reason = o.reason;
    for (char& c : reason)
      if (c == ',' || c == '\n' || c == '"') c = ';';
    csv << o.name << ',' << o.tag << ',' << (o.delivered ? 1 : 0) << ',' << o.order << ','
        << (o.delivered ? std::to_string(o.delivered_at_s) : std::string("")) << ',' << o.attempts << ','
        << o.push_time_s << ',' << o.path_m << ',' << o.mass_kg << ',' << o.goal.x() << ',' << o.goal.y() << ','
        << o.final_position.x() << ',' << o.final_position.y() << ',' << (o.corridor_violated ? 1 : 0) << ','
        << o.static_violations << ',' << o.static_violations_circle << ',' << (o.shoved_in ? 1 : 0) << ',' << reason
        << '\n';
  }
  writeFileAtomically(dir / "tidy.csv", csv.str());
}

}  // namespace cp::pipeline
