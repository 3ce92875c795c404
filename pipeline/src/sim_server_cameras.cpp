#include "pipeline/sim_server_cameras.hpp"

// httplib.h: the cp_httplib target (through robot_io) carries the macros
// Debian's libcpp-httplib.so was built with.
#include <httplib.h>
#include <spdlog/spdlog.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "robot_io/robotino_url.hpp"

namespace cp::pipeline {

namespace {

/// The server's camera list: mount -> stream path. Throws as documented.
std::map<std::string, std::string> askCameras(const Scene& scene) {
  const robot_io::RobotinoUrl url = robot_io::parseRobotinoUrl(scene.robot.rest.url);
  const std::string where = url.str() + "/sim/cameras";
  httplib::Client client(url.host, url.port);
  client.set_connection_timeout(2, 0);
  client.set_read_timeout(2, 0);
  client.set_write_timeout(2, 0);
  const auto res = client.Get(url.base_path + "/sim/cameras");
  if (!res)
    throw RuntimeFault("robot unreachable: " + where + " (asked for the cameras of camera.source 'sim'): " +
                       httplib::to_string(res.error()));
  const std::string hint = scene.file.string() + ": camera.source: 'sim' is the simulated room's camera, and " +
                           where + " ";
  if (res->status != 200)
    throw InputError(hint + "answered " + std::to_string(res->status) +
                     " (not a corridor_push sim-server): give the camera with --camera SRC");
  const auto j = nlohmann::json::parse(res->body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.contains("cameras") || !j["cameras"].is_array())
    throw InputError(hint + "did not answer a camera list: give the camera with --camera SRC");
  std::map<std::string, std::string> streams;
  for (const auto& c : j["cameras"])
    if (c.is_object() && c.value("mount", "") != "" && c.contains("stream") && c["stream"].is_string())
      streams[c["mount"].get<std::string>()] = c["stream"].get<std::string>();
  return streams;
}

}  // namespace

void useSimServerCameras(Scene& scene) {
  std::vector<CameraSection*> sims;
  for (CameraSection& c : scene.cameras)
    if (c.source == "sim") sims.push_back(&c);
  if (sims.empty() || scene.robot.driver != "robotino_rest") return;
  const auto streams = askCameras(scene);
  const std::string base = robot_io::parseRobotinoUrl(scene.robot.rest.url).str();
  for (CameraSection* c : sims) {
    const auto it = streams.find(c->mount);
    if (it == streams.end())
      throw InputError(scene.file.string() + ": camera.source: 'sim' (mount " + c->mount + "): the sim-server at " +
                       base + " serves no " + c->mount + " camera (" + base + "/sim/cameras)");
    c->source = base + it->second;
    spdlog::info("camera ({}): {}, as the sim-server lists it", c->mount, c->source);
  }
}

}  // namespace cp::pipeline
