#include "control/params.hpp"

#include <algorithm>
#include <sstream>

#include "control/controller_factory.hpp"
#include "control/skill_param_table.hpp"
#include "core/errors.hpp"

namespace cp::control {

namespace {

/// `where` is "file: controller" (append ".key") or "file: " (append "key").
std::string keyName(const std::string& where, const std::string& key) {
  const bool open = where.size() >= 2 && where.compare(where.size() - 2, 2, ": ") == 0;
  return where + (open ? "" : ".") + key;
}

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& why, double v) {
  std::ostringstream os;
  os << keyName(where, key) << ": " << why << " (got " << v << ")";
  throw InputError(os.str());
}

void checkRange(const SkillParamDecl& d, double v, const std::string& where) {
  const bool above_lo = d.lo_open ? v > d.lo : v >= d.lo;
  if (above_lo && v <= d.hi) return;
  std::string why = "must be in " + d.rangeText();
  if (*d.unit) why += std::string(" ") + d.unit;
  fail(where, d.key, why, v);
}

}  // namespace

void validate(const SkillParams& p, const std::string& where) {
  for (const SkillParamDecl& d : skillParamDecls())
    if (d.kind == SkillParamDecl::Kind::Number) checkRange(d, p.*d.number, where);
  const auto names = controllerNames();
  if (std::find(names.begin(), names.end(), p.type) == names.end()) {
    std::string valid;
    for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError(keyName(where, "type") + ": unknown controller '" + p.type + "' (valid: " + valid + ")");
  }
  // What one key's range cannot say: keys bounded by another key.
  if (p.v_min > p.v_max) fail(where, "v_min", "must not exceed v_max", p.v_min);
  if (p.sigma_alpha_min > p.sigma_alpha_max)
    fail(where, "sigma_alpha_min", "must not exceed sigma_alpha_max", p.sigma_alpha_min);
  if (p.goal_slowdown_min_speed > p.v_max)
    fail(where, "goal_slowdown_min_speed", "must be in [0, v_max]", p.goal_slowdown_min_speed);
  if (p.done_margin >= p.goal_tolerance) fail(where, "done_margin", "must be < goal_tolerance", p.done_margin);
}

SkillParams loadSkillParams(const cp::YamlReader& node) {
  SkillParams p;
  const YAML::Node& n = node.node();
  if (n && n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      // A mapping or list used as a key (found by fuzz/skill_params) is bad input, not a crash.
      if (!it->first.IsScalar()) {
        std::string where = node.where("");
        if (!where.empty() && where.back() == '.') where.pop_back();
        throw InputError(where + ": keys must be plain names");
      }
      const std::string key = it->first.as<std::string>();
      if (findSkillParam(key)) continue;
      const std::string hint = nearestSkillParam(key);
      node.fail(key, "unknown controller parameter" +
                         (hint.empty() ? std::string(" (the keys: control/README.md, \"Parameters\")")
                                       : " (did you mean '" + hint + "'?)"));
    }
  }
  for (const SkillParamDecl& d : skillParamDecls()) {
    if (!node.has(d.key)) continue;
    switch (d.kind) {
      case SkillParamDecl::Kind::Number: p.*d.number = node.get<double>(d.key, p.*d.number); break;
      case SkillParamDecl::Kind::Flag: p.*d.flag = node.get<bool>(d.key, p.*d.flag); break;
      case SkillParamDecl::Kind::Text: p.*d.text = node.get<std::string>(d.key, p.*d.text); break;
    }
    p.explicit_keys.push_back(d.key);
  }
  // Name the file in range errors too: "scene.yaml: controller.v_max: ...".
  std::string where = node.where("");
  if (!where.empty() && where.back() == '.') where.pop_back();
  validate(p, where);
  return p;
}

}  // namespace cp::control
