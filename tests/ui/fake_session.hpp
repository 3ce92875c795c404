#pragma once
// A stand-in for the push pipeline behind a ConsoleServer: a 10 m x 6 m room
// with one obstacle, a planned path, and a robot that pushes an object along
// it in simulated steps once Start is pressed. It answers goals (refused in
// the obstacle or off the map) and Stop like the app will.
#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ui/console_server.hpp"

namespace cp::ui::testing {

class FakeSession {
 public:
  /// Wires the callbacks into `server` (call before server.start()).
  explicit FakeSession(ConsoleServer& server, double wall_step_s = 0.03);
  ~FakeSession();
  FakeSession(const FakeSession&) = delete;
  FakeSession& operator=(const FakeSession&) = delete;

  /// Starts publishing (waiting ticks until Start, then the push).
  void run();
  void join();

  int starts() const { return starts_; }
  int stops() const { return stops_; }
  /// Wall clock (ms since the epoch) of the first Stop, 0 before it.
  long long firstStopEpochMs() const { return first_stop_ms_; }
  std::optional<Vec2> acceptedGoal() const;
  double simTime() const;

  static constexpr double kObstacleX0 = 4.5, kObstacleX1 = 5.5, kObstacleY0 = 2.6, kObstacleY1 = 3.6;

 private:
  std::optional<std::string> onGoal(double x, double y);
  void replan(const Vec2& goal);
  void loop();
  cv::Mat renderOverlay() const;

  ConsoleServer& server_;
  double wall_step_s_;
  std::atomic<int> starts_{0}, stops_{0};
  std::atomic<long long> first_stop_ms_{0};
  std::atomic<bool> started_{false}, stopped_{false}, quit_{false};
  mutable std::mutex mutex_;
  std::vector<Vec2> path_;
  std::optional<Vec2> goal_;
  double s_ = 0.0;  // arc length the object has travelled
  double t_ = 0.0;
  std::thread thread_;
};

}  // namespace cp::ui::testing
