#include "console_json.hpp"

#include "core/palette.hpp"

namespace cp::ui {

using nlohmann::json;

json vecJson(const Vec2& v) { return {{"x", v.x()}, {"y", v.y()}}; }

static json optionalVec(const std::optional<Vec2>& v) { return v ? vecJson(*v) : json(nullptr); }

static json moversJson(const std::vector<MoverView>& movers) {
  json a = json::array();
  for (const MoverView& m : movers)
    a.push_back({{"x", m.position.x()}, {"y", m.position.y()}, {"vx", m.velocity.x()}, {"vy", m.velocity.y()},
                 {"radius", m.radius}});
  return a;
}

static json linkJson(const std::optional<RobotLink>& link) {
  if (!link) return nullptr;
  return {{"driver", link->driver},
          {"state", link->state},
          {"error", link->error},
          {"bumper", link->bumper ? json(*link->bumper) : json(nullptr)},
          {"battery_v", link->battery_v},
          {"battery_low", link->battery_low}};
}

json paletteJson() {
  return {{"robot", palette::hex(palette::kRobot)},        {"object", palette::hex(palette::kObject)},
          {"goal", palette::hex(palette::kGoal)},          {"path", palette::hex(palette::kPath)},
          {"corridor", palette::hex(palette::kCorridorEdge)}, {"target", palette::hex(palette::kTarget)}};
}

json tickJson(const TickInfo& k) {
  return {
      {"t", k.t},
      {"push_t", k.push_t},
      {"link", linkJson(k.link)},
      {"state", k.state},
      {"reason", k.reason},
      {"robot", {{"x", k.robot.x}, {"y", k.robot.y}, {"yaw", k.robot.yaw}, {"ok", k.robot_ok}}},
      {"object",
       {{"x", k.object.x()}, {"y", k.object.y()}, {"radius", k.object_radius}, {"ok", k.object_ok}}},
      {"target", optionalVec(k.target)},
      {"movers", moversJson(k.movers)},
      {"monitor", k.monitor},
      {"monitor_scale", k.monitor_scale},
      {"zone", k.zone ? json{{"dx", k.zone->direction.x()},
                             {"dy", k.zone->direction.y()},
                             {"stop_m", k.zone->stop_m},
                             {"slowdown_m", k.zone->slowdown_m},
                             {"object", k.zone->object}}
                      : json(nullptr)},
      {"command", {{"vx", k.command.vx}, {"vy", k.command.vy}, {"wz", k.command.wz}}},
      {"speed", k.speed},
      {"gamma", k.gamma},
      {"mu_gamma", k.mu_gamma},
      {"psi_push", k.psi_push},
      {"alpha", k.alpha},
      {"mu_alpha", k.mu_alpha},
      {"sigma_alpha", k.sigma_alpha},
      {"timings",
       {{"detect_ms", k.timings.detect},
        {"estimate_ms", k.timings.estimate},
        {"skill_ms", k.timings.skill},
        {"send_ms", k.timings.send}}},
  };
}

CorridorEdges corridorEdges(const std::vector<Vec2>& path, const std::vector<double>& widths) {
  CorridorEdges edges;
  if (path.size() < 2 || widths.empty()) return edges;
  for (std::size_t i = 0; i < path.size(); ++i) {
    // Tangent from the neighbours (central difference inside, one-sided at the ends).
    const Vec2 a = path[i == 0 ? 0 : i - 1];
    const Vec2 b = path[i + 1 < path.size() ? i + 1 : i];
    Vec2 tangent = b - a;
    const double n = tangent.norm();
    if (n <= 0.0) tangent = Vec2(1.0, 0.0);
    else tangent /= n;
    const Vec2 normal(-tangent.y(), tangent.x());
    const double w = widths.size() == path.size() ? widths[i] : widths.front();
    edges.left.push_back(path[i] + 0.5 * w * normal);
    edges.right.push_back(path[i] - 0.5 * w * normal);
  }
  return edges;
}

static json points(const std::vector<Vec2>& pts) {
  json out = json::array();
  for (const Vec2& p : pts) out.push_back({p.x(), p.y()});
  return out;
}

static json roomJson(const std::vector<RoomObjectView>& room) {
  json a = json::array();
  for (const RoomObjectView& o : room)
    a.push_back({{"name", o.name},
                 {"status", o.status},
                 {"x", o.position.x()},
                 {"y", o.position.y()},
                 {"radius", o.radius},
                 {"order", o.order},
                 {"reason", o.reason}});
  return a;
}

json sceneJson(const SceneInfo& s) {
  json map = nullptr;
  if (!s.map.empty()) {
    map = {{"url", "/api/map.png"},
           {"width", s.map.cols},
           {"height", s.map.rows},
           {"resolution", s.map_resolution},
           {"origin", {s.map_origin.x(), s.map_origin.y()}}};
  }
  const CorridorEdges edges = corridorEdges(s.path, s.corridor_widths);
  json corridor = nullptr;
  if (!edges.left.empty()) {
    corridor = {{"left", points(edges.left)},
                {"right", points(edges.right)},
                {"widths", s.corridor_widths}};
  }
  return {{"map", map},
          {"path", points(s.path)},
          {"corridor", corridor},
          {"goal", optionalVec(s.goal)},
          {"robot_radius", s.robot_radius},
          {"object_radius", s.object_radius},
          {"room", roomJson(s.room)},
          {"palette", paletteJson()}};
}

}  // namespace cp::ui
