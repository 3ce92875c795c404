#pragma once
// Everything the console knows, behind one mutex. Writers (the control loop)
// only copy values in; readers (server threads) build JSON from a copy taken
// under the lock, so the loop never waits for serialisation.
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ui/console_data.hpp"

namespace cp::ui {

class ConsoleState {
 public:
  explicit ConsoleState(std::size_t history_capacity);

  void setScene(const SceneInfo& scene);
  void publishTick(const TickInfo& tick);
  void publishEnd(const nlohmann::json& summary);
  /// Keeps the last `capacity` lines (ConsoleServer::kLogLines).
  void publishLog(const LogLine& line, std::size_t capacity);
  void setGoal(const Vec2& goal);
  void markStarted();
  void markStopped();
  bool started() const;

  /// GET /api/state: the latest tick plus goal, flags and version counters.
  nlohmann::json stateJson(std::uint64_t frame_seq) const;
  nlohmann::json sceneJson() const;
  /// GET /api/history: ticks with sequence number >= since, as columns.
  nlohmann::json historyJson(std::uint64_t since) const;
  /// The map as PNG bytes (encoded on first request after each setScene).
  std::string mapPng() const;

 private:
  mutable std::mutex mutex_;
  SceneInfo scene_;
  std::uint64_t scene_version_ = 0;
  std::optional<Vec2> goal_;
  bool started_ = false, stopped_ = false, ended_ = false;
  nlohmann::json summary_;
  std::optional<TickInfo> latest_;
  std::deque<LogLine> log_;
  std::uint64_t log_next_ = 0;  ///< lines logged in all (the page tells new from seen)
  // Ring of the last ticks; tick number n lives at n % capacity.
  std::vector<TickInfo> ring_;
  std::uint64_t next_seq_ = 0;

  mutable std::mutex png_mutex_;  // guards the cache only, never held with mutex_ while encoding
  mutable std::string png_;
  mutable std::uint64_t png_version_ = 0;
};

}  // namespace cp::ui
