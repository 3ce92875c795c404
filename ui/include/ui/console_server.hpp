#pragma once
// The operator's console: an HTTP server (cpp-httplib) with the page, a JSON
// API and the live camera overlay as MJPEG (ui/README.md lists the endpoints).
//
// Threading: the publish* calls come from the control loop and never block
// it: they copy under a short mutex and return; JSON is built and JPEGs are
// encoded on the server's or the encoder's threads. The callbacks run on a
// server thread, in the request handler, before the reply is sent.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>

#include "ui/console_data.hpp"

namespace cp::ui {

struct ConsoleOptions {
  std::string host = "127.0.0.1";
  int port = 0;       ///< 0: any free port (url() tells which)
  std::string token;  ///< required when host is not a loopback address
  int worker_threads = 32;  ///< HTTP workers: page, API and the MJPEG streams
  int max_streams = 8;      ///< concurrent /video.mjpg viewers; more get 503
  std::size_t history_capacity = 6000;  ///< ticks kept for /api/history
  int jpeg_quality = 80;
  /// Frames per second per viewer at most: a console needs no more, and
  /// every viewer decodes each frame (5 laptops at camera rate add up).
  double max_video_fps = 15.0;
};

/// A goal request's answer: nullopt accepts it, a message refuses it (400).
using GoalHandler = std::function<std::optional<std::string>(double x, double y)>;

class ConsoleServer {
 public:
  /// Throws cp::InputError (naming --ui-token) when host is not a loopback
  /// address and no token is given.
  explicit ConsoleServer(ConsoleOptions options);
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  // Set the callbacks before start(). Without onGoal, goals are refused (409).
  void onGoal(GoalHandler handler);
  void onStart(std::function<void()> handler);
  void onStop(std::function<void()> handler);

  /// Binds and serves; throws cp::RuntimeFault when the port cannot be bound.
  void start();
  /// Ends every stream and joins the server threads; idempotent.
  void stop();
  /// http://HOST:PORT/ once started.
  std::string url() const;
  int port() const;

  // Data in, from the control loop.
  void setScene(const SceneInfo& scene);
  void publishTick(const TickInfo& tick);
  /// BGR overlay; newest frame wins, encoded off the caller's thread.
  void publishFrame(const cv::Mat& overlay_bgr);
  void publishEnd(const nlohmann::json& summary);
  /// For runs that start on their own (no --hold): the page then shows
  /// "started" without a Start click.
  void markStarted();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::ui
