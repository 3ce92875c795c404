// Task-level check of the pushing skill (not a micro-benchmark): runs the
// paper's Table I protocol in control's Box2D check world (checkworld/)
// for the named controllers and prints success rates per path and width.
//   control_table [controllers=paper,ours] [trials=5] [widths=1.8,1.6,1.4,1.0] [verbose=0] [object|all] [path] [first seed=1000]
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "checkworld/box2d_push_world.hpp"
#include "control/controller_factory.hpp"

using namespace cp::control;
namespace checkworld = cp::checkworld;

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  const auto names = split(argc > 1 ? argv[1] : "paper,ours");
  const int trials = argc > 2 ? std::stoi(argv[2]) : 5;
  std::vector<double> widths;
  for (const auto& w : split(argc > 3 ? argv[3] : "1.8,1.6,1.4,1.0")) widths.push_back(std::stod(w));
  const bool verbose = argc > 4 && std::string(argv[4]) != "0";
  const std::string only_object = argc > 5 ? argv[5] : "";
  const std::string only_path = argc > 6 ? argv[6] : "";
  const unsigned seed0 = argc > 7 ? static_cast<unsigned>(std::stoul(argv[7])) : 1000u;
  std::vector<checkworld::ObjectSpec> objects;
  for (const auto& o : checkworld::standardObjects())
    if (only_object.empty() || only_object == "all" || o.name == only_object) objects.push_back(o);
  for (const auto& spec_name : names) {
    // "name@key=value@key=value": parameter overrides, read like the scene's controller: mapping.
    const auto at = spec_name.find('@');
    const std::string name = spec_name.substr(0, at);
    std::string yaml = "{type: " + name;  // ours keeps the overridden keys (explicit_keys)
    if (at != std::string::npos) {
      std::stringstream ss(spec_name.substr(at + 1));
      for (std::string kv; std::getline(ss, kv, '@');) {
        const auto eq = kv.find('=');
        yaml += ", " + kv.substr(0, eq) + ": " + kv.substr(eq + 1);
      }
    }
    yaml += "}";
    const SkillParams params = loadSkillParams(cp::YamlReader(YAML::Load(yaml), "argv", "controller"));
    auto ctrl = makeController(name, params);
    std::printf("controller %s: success (delivered)  [%d trials x %zu objects per cell]\n", spec_name.c_str(), trials,
                objects.size());
    for (const char* path_name : {"straight", "sine"}) {
      if (!only_path.empty() && only_path != path_name) continue;
      std::printf("  %-9s", path_name);
      for (double w : widths) {
        int ok = 0, delivered = 0, n = 0;
        double time = 0.0;
        for (const auto& obj : objects) {
          for (int k = 0; k < trials; ++k) {
            checkworld::TrialSpec spec;
            spec.path = std::string(path_name) == "straight" ? checkworld::straightPath() : checkworld::sinePath();
            spec.width = w;
            spec.object = obj;
            spec.seed = seed0 + static_cast<unsigned>(k);
            // CP_NOISE (m), CP_DT (s), CP_ACCEL (m/s^2): vary the world to check robustness.
            if (const char* v = std::getenv("CP_NOISE")) spec.noise = std::stod(v);
            if (const char* v = std::getenv("CP_DT")) spec.dt = std::stod(v);
            if (const char* v = std::getenv("CP_ACCEL")) spec.max_accel = std::stod(v);
            const auto r = checkworld::runTrial(*ctrl, spec);
            ++n;
            delivered += r.delivered;
            ok += r.delivered && !r.violated;
            time += r.time;
            if (verbose && !(r.delivered && !r.violated))
              std::printf("\n    fail %s w=%.1f %s seed=%u: %s (%s) viol robot=%.3f object=%.3f at t=%.0f err=%.2f t=%.0f",
                          path_name, w, obj.name.c_str(), spec.seed, r.end_state.c_str(), r.reason.c_str(),
                          r.max_robot_violation, r.max_object_violation, r.violation_time, r.final_error, r.time);
          }
        }
        std::printf("  w=%.1f: %3.0f%% (%3.0f%%) %4.0fs", w, 100.0 * ok / n, 100.0 * delivered / n, time / n);
      }
      std::printf("\n");
    }
  }
  return 0;
}
