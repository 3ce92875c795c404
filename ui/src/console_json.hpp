#pragma once
// The JSON the page reads (ui/README.md documents every field). NaN becomes
// null (nlohmann does that on dump), so the page can tell unknown from zero.
#include <vector>

#include <nlohmann/json.hpp>

#include "ui/console_data.hpp"

namespace cp::ui {

nlohmann::json vecJson(const Vec2& v);
nlohmann::json tickJson(const TickInfo& tick);
/// core's palette as CSS colours, by thing: the page draws with these.
nlohmann::json paletteJson();
/// Map geometry (not the pixels: those are /api/map.png), path, corridor edges.
nlohmann::json sceneJson(const SceneInfo& scene);

/// The corridor's edges: each path point offset by half the local width along
/// the path's normal (left = +normal). Empty when there is no width.
struct CorridorEdges {
  std::vector<Vec2> left;
  std::vector<Vec2> right;
};
CorridorEdges corridorEdges(const std::vector<Vec2>& path, const std::vector<double>& widths);

}  // namespace cp::ui
