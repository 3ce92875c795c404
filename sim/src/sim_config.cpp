#include "sim/sim_config.hpp"

#include <functional>
#include <map>
#include <string>

#include "core/errors.hpp"

namespace cp::sim {

namespace {

// A table of key -> setter; unknown keys are reported with the valid ones.
class KeyTable {
 public:
  explicit KeyTable(const YamlReader& r) : r_(r) {}
  /// A number within [lo, hi], declared with its key.
  void number(const std::string& key, double& field, double lo, double hi) {
    setters_[key] = [this, key, &field, lo, hi] { field = r_.number(key, field, lo, hi); };
  }
  void integer(const std::string& key, int& field, int lo, int hi) {
    setters_[key] = [this, key, &field, lo, hi] {
      const int v = r_.get<int>(key);
      if (v < lo || v > hi)
        r_.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(v) + ")");
      field = v;
    };
  }
  void flag(const std::string& key, bool& field) {
    setters_[key] = [this, key, &field] { field = r_.get<bool>(key); };
  }
  void seed(const std::string& key, std::uint64_t& field) {
    setters_[key] = [this, key, &field] { field = r_.get<std::uint64_t>(key); };
  }
  void colour(const std::string& key, std::array<double, 3>& field) {
    setters_[key] = [this, key, &field] {
      const auto v = r_.get<std::vector<double>>(key);
      if (v.size() != 3) r_.fail(key, "must be [b, g, r]");
      for (int i = 0; i < 3; ++i) {
        if (!(v[i] >= 0.0 && v[i] <= 255.0)) r_.fail(key, "components must be in 0..255");
        field[i] = v[i];
      }
    };
  }
  void apply() {
    const YAML::Node& n = r_.node();
    if (!n || n.IsNull()) return;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      auto s = setters_.find(key);
      if (s == setters_.end()) {
        std::string valid;
        for (const auto& [k, f] : setters_) valid += (valid.empty() ? "" : ", ") + k;
        r_.fail(key, "unknown key (valid: " + valid + ")");
      }
      s->second();
    }
  }

 private:
  const YamlReader& r_;
  std::map<std::string, std::function<void()>> setters_;
};

template <typename T, typename Validate>
T checked(const YamlReader& r, T p, Validate validate) {
  try {
    validate(p);
  } catch (const InputError& e) {
    throw InputError(r.file() + ": " + e.what());
  }
  return p;
}

}  // namespace

WorldParams readWorldParams(const YamlReader& r, const WorldParams& defaults) {
  WorldParams p = defaults;
  KeyTable t(r);
  t.number("robot_radius", p.robot_radius, 0.05, 1.0);
  t.number("robot_mass", p.robot_mass, 0.1, 1000.0);
  t.number("max_linear_accel", p.max_linear_accel, 0.01, 100.0);
  t.number("max_angular_accel", p.max_angular_accel, 0.01, 100.0);
  t.number("max_speed", p.max_speed, 0.01, 10.0);
  t.number("max_angular_speed", p.max_angular_speed, 0.01, 20.0);
  t.number("max_drive_force", p.max_drive_force, 0.1, 1e5);
  t.number("max_drive_torque", p.max_drive_torque, 0.01, 1e4);
  t.number("drive_integral_time", p.drive_integral_time, 1e-4, 10.0);
  t.number("floor_friction_scale", p.floor_friction_scale, 0.01, 100.0);
  t.number("gravity", p.gravity, 0.1, 100.0);
  t.number("obstacle_friction", p.obstacle_friction, 0.0, 10.0);
  t.flag("map_border_walls", p.map_border_walls);
  t.integer("max_support_points", p.max_support_points, 3, 10000);
  t.number("physics_dt", p.physics_dt, 1e-5, 0.05);
  t.integer("velocity_iterations", p.velocity_iterations, 1, 1000);
  t.integer("position_iterations", p.position_iterations, 1, 1000);
  t.number("odometry_scale_sigma", p.odometry_scale_sigma, 0.0, 1.0);
  t.number("odometry_yaw_bias_sigma", p.odometry_yaw_bias_sigma, 0.0, 1.0);
  t.flag("odometry_starts_at_zero", p.odometry_starts_at_zero);
  t.number("distance_sensor_range", p.distance_sensor_range, 0.01, 10.0);
  t.number("distance_sensor_noise", p.distance_sensor_noise, 0.0, 1.0);
  t.number("person_yield_margin", p.person_yield_margin, 0.0, 5.0);
  t.number("rest_speed", p.rest_speed, 1e-4, 1.0);
  t.number("person_patience", p.person_patience, 0.0, 86400.0);
  // Each range declared with its key above (kg, m/s, m/s^2, N, s ...): far
  // beyond any Robotino, they keep a typo such as 1e308 out of the physics;
  // validate() then checks what depends on more than one key.
  t.apply();
  return checked(r, p, [](const WorldParams& q) { validate(q); });
}

NoiseParams readNoiseParams(const YamlReader& r, const NoiseParams& defaults) {
  NoiseParams p = defaults;
  KeyTable t(r);
  t.number("position_sigma", p.position_sigma, 0.0, 1.0);
  t.number("yaw_sigma", p.yaw_sigma, 0.0, 3.2);
  t.number("radius_sigma", p.radius_sigma, 0.0, 1.0);
  t.number("latency", p.latency, 0.0, 1.0);
  t.number("dropout_prob", p.dropout_prob, 0.0, 1.0);
  t.number("dropout_persistence", p.dropout_persistence, 0.0, 1.0);
  t.apply();
  return checked(r, p, [](const NoiseParams& q) { validate(q); });
}

RenderParams readRenderParams(const YamlReader& r, const RenderParams& defaults) {
  RenderParams p = defaults;
  KeyTable t(r);
  t.number("noise_sigma", p.noise_sigma, 0.0, 255.0);
  t.number("blur_sigma", p.blur_sigma, 0.0, 50.0);
  t.seed("seed", p.seed);
  t.integer("supersampling", p.supersampling, 1, 8);
  t.colour("floor_bgr", p.floor_bgr);
  t.colour("obstacle_bgr", p.obstacle_bgr);
  t.colour("robot_bgr", p.robot_bgr);
  t.number("tag_black", p.tag_black, 0.0, 255.0);
  t.number("tag_white", p.tag_white, 0.0, 255.0);
  t.number("floor_tile", p.floor_tile, 0.0, 100.0);
  t.apply();
  if (!(p.noise_sigma >= 0.0)) r.fail("noise_sigma", "must be >= 0");
  if (!(p.blur_sigma >= 0.0)) r.fail("blur_sigma", "must be >= 0");
  if (p.supersampling < 1 || p.supersampling > 8) r.fail("supersampling", "must be in 1..8");
  if (!(p.floor_tile >= 0.0)) r.fail("floor_tile", "must be >= 0");
  return p;
}

}  // namespace cp::sim
