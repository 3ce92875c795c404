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
  void number(const std::string& key, double& field) {
    setters_[key] = [this, key, &field] { field = r_.get<double>(key); };
  }
  void integer(const std::string& key, int& field) {
    setters_[key] = [this, key, &field] { field = r_.get<int>(key); };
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
  t.number("robot_radius", p.robot_radius);
  t.number("robot_mass", p.robot_mass);
  t.number("max_linear_accel", p.max_linear_accel);
  t.number("max_angular_accel", p.max_angular_accel);
  t.number("max_speed", p.max_speed);
  t.number("max_angular_speed", p.max_angular_speed);
  t.number("max_drive_force", p.max_drive_force);
  t.number("max_drive_torque", p.max_drive_torque);
  t.number("drive_integral_time", p.drive_integral_time);
  t.number("floor_friction_scale", p.floor_friction_scale);
  t.number("gravity", p.gravity);
  t.number("obstacle_friction", p.obstacle_friction);
  t.flag("map_border_walls", p.map_border_walls);
  t.integer("max_support_points", p.max_support_points);
  t.number("physics_dt", p.physics_dt);
  t.integer("velocity_iterations", p.velocity_iterations);
  t.integer("position_iterations", p.position_iterations);
  t.number("odometry_scale_sigma", p.odometry_scale_sigma);
  t.number("odometry_yaw_bias_sigma", p.odometry_yaw_bias_sigma);
  t.flag("odometry_starts_at_zero", p.odometry_starts_at_zero);
  t.apply();
  return checked(r, p, [](const WorldParams& q) { validate(q); });
}

NoiseParams readNoiseParams(const YamlReader& r, const NoiseParams& defaults) {
  NoiseParams p = defaults;
  KeyTable t(r);
  t.number("position_sigma", p.position_sigma);
  t.number("yaw_sigma", p.yaw_sigma);
  t.number("radius_sigma", p.radius_sigma);
  t.number("latency", p.latency);
  t.number("dropout_prob", p.dropout_prob);
  t.number("dropout_persistence", p.dropout_persistence);
  t.apply();
  return checked(r, p, [](const NoiseParams& q) { validate(q); });
}

RenderParams readRenderParams(const YamlReader& r, const RenderParams& defaults) {
  RenderParams p = defaults;
  KeyTable t(r);
  t.number("noise_sigma", p.noise_sigma);
  t.number("blur_sigma", p.blur_sigma);
  t.seed("seed", p.seed);
  t.integer("supersampling", p.supersampling);
  t.colour("floor_bgr", p.floor_bgr);
  t.colour("obstacle_bgr", p.obstacle_bgr);
  t.colour("robot_bgr", p.robot_bgr);
  t.number("tag_black", p.tag_black);
  t.number("tag_white", p.tag_white);
  t.number("floor_tile", p.floor_tile);
  t.apply();
  if (!(p.noise_sigma >= 0.0)) r.fail("noise_sigma", "must be >= 0");
  if (!(p.blur_sigma >= 0.0)) r.fail("blur_sigma", "must be >= 0");
  if (p.supersampling < 1 || p.supersampling > 8) r.fail("supersampling", "must be in 1..8");
  if (!(p.floor_tile >= 0.0)) r.fail("floor_tile", "must be >= 0");
  return p;
}

}  // namespace cp::sim
